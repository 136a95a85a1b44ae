#!/usr/bin/env bash
# City crops at random angles (docs/decisions.md, "City crops at random angles"): the
# more-data trial (scripts/more_data.sh: the fifth model, six more epochs 27–32 at 3·10⁻⁴ on
# the 4000-map dataset, its loss, exported at validation recall 0.98) with one change: every
# city crop of the dataset is turned by a random angle (`cnrrt dataset --rotate-city-crops`),
# so the axis-aligned Berlin streets also come diagonal, as Boston's are. The more-data model
# is the control. Then the three models (the fifth, the control, this one): inference and load
# time (timings.md), the tuning collection and 100 fresh city crops (numpy seed 99315), both
# for the choice, and a held-out sample of fresh seeds (91 500 upwards; for the report),
# paired with the fifth model (paired.md) and with the control (paired-with-more-data.md; the
# control with the fifth model in paired-more-data-with-fifth.md); last, the fifth model's gap
# pooled over its seven held-out samples:
#   scripts/city_rotation.sh [train] [evaluate]      (both when none is named)
# berlin.md and turned-probe.md are made by the commands written in them. On 2 cores training
# takes about 31 minutes and the evaluation about 7, one run at a time (more_data_setup also
# writes the unturned dataset, the control's, which this script does not read);
# the control's run folder must be there (committed: training/runs/more-data). The run's
# folder, training/runs/city-rotation, is committed after training.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/trial.sh   # more_data_trial, train_candidate, evaluate_candidate
more_data_trial city-rotation "$@"   # sets out, control, results
data=target/dataset-40k-rotated   # train_more_data reads `data`
dataset_three_scales_rotated $data 4000
for stage in $stages; do
    case $stage in
    train) train_candidate city-rotation ;;
    evaluate)
        # The fifth model's gap pooled over its seven held-out samples (1400 maps per set).
        evaluate_candidate 99315 91500 scripts/city_rotation.sh docs/results/more-data/gap.json \
            docs/results/city-oversample/gap.json ;;
    esac
done
