#!/usr/bin/env bash
# City crops drawn three times (docs/decisions.md, "City crops drawn three times"): the
# more-data trial (scripts/more_data.sh: the fifth model, six more epochs 27–32 at 3·10⁻⁴ on
# the 4000-map dataset, its loss, exported at validation recall 0.98) with one change: each
# epoch draws every training sample of a city-crop map three times (`train.py --oversample
# city-crop=3`), so the crops are 3/10 of the draws instead of 1/8. The more-data model is the
# control. Then the three models (the fifth, the control, this one): inference and load time
# (timings.md), the tuning collection and 100 fresh city crops (numpy seed 99707), both for the
# choice, and a held-out sample of fresh seeds (92 500 upwards; for the report), paired with the
# fifth model (paired.md) and with the control (paired-with-more-data.md; the control with the
# fifth model in paired-more-data-with-fifth.md); last, the fifth model's gap pooled over its
# six held-out samples:
#   scripts/city_oversample.sh [train] [evaluate]      (both when none is named)
# On 2 cores training takes about 41 minutes and the evaluation about 7, one run at a time;
# the control's run folder must be there (committed: training/runs/more-data). The run's
# folder, training/runs/city-oversample, is committed after training.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/trial.sh   # more_data_trial, train_candidate, evaluate_candidate
more_data_trial city-oversample "$@"   # sets out, control, results
for stage in $stages; do
    case $stage in
    train) train_candidate city-oversample --oversample city-crop=3 ;;
    evaluate)
        # The fifth model's gap pooled over its six held-out samples (1200 maps per set).
        evaluate_candidate 99707 92500 scripts/city_oversample.sh docs/results/more-data/gap.json ;;
    esac
done
