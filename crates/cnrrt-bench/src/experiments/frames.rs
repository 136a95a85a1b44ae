//! `cnrrt-bench frames`: frame policies for maps larger than 224 (docs/results/frames/), and
//! the frame-policy table `cnrrt-bench guidance` prints for its first model.
//!
//! Each policy frames every query of the large sets; the table gives the waypoint recall, the
//! share of queries the policy ran at the map's own resolution rather than squashed, the
//! inference time, and the success and length of the learned planners with that region.
//! Three sets of large maps: the tuning collection's (for choosing a policy's numbers), the
//! evaluation collection's (the Berlin street maps and `large-896`), and a held-out sample
//! of synthetic family maps drawn at 512 and 1024 cells a side from seeds nothing else uses.
use super::Failure;
use crate::reliability::{
    Collection, MaskSource, SetProblem, Variant, collection_problems, large_family_problems,
    median, recall_of, run_reliability,
};
use crate::report::{fmt_value, provenance, save};
use cnrrt::{FramePolicy, PlannerKind, Predictor, Profile};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The first seed of the held-out large sample: past every seed range the project draws
/// elsewhere (the dataset's 10 000–12 499, the tuning collection's 50 000–76 999,
/// `large-896`'s 86 000+, `cnrrt-bench gap`'s 90 000+, `scripts/region_walk_probe.py`'s
/// 91 001+). The 1024 maps start 1 000 seeds later. `scripts/frame_policies.sh` draws a
/// second sample from 97 000 (`--first-seed`).
pub const FIRST_SEED: u64 = 95_000;

/// Which large maps `cnrrt-bench frames` runs on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrameSets {
    /// The tuning collection's large sets: for choosing a policy's numbers.
    Tune,
    /// The evaluation collection's: the Berlin street maps and `large-896`.
    Eval,
    /// Fresh synthetic family maps at 512 and 1024 a side (`--first-seed` on, [`FIRST_SEED`]
    /// by default).
    HeldOut,
}

impl std::str::FromStr for FrameSets {
    type Err = String;
    /// `tune`, `eval` or `held-out`.
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "tune" => Ok(FrameSets::Tune),
            "eval" => Ok(FrameSets::Eval),
            "held-out" => Ok(FrameSets::HeldOut),
            other => Err(format!(
                "unknown set of large maps {other:?}; expected tune, eval or held-out"
            )),
        }
    }
}

impl std::fmt::Display for FrameSets {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            FrameSets::Tune => "tune",
            FrameSets::Eval => "eval",
            FrameSets::HeldOut => "held-out",
        })
    }
}

/// The command line of `cnrrt-bench frames`.
#[derive(Clone, Debug, clap::Args)]
pub struct FramesArgs {
    /// The guidance model (an ONNX file whose input size is free).
    #[arg(long, default_value = "fixtures/models/guidance.onnx")]
    pub model: PathBuf,
    /// Frame policies (comma-separated: squash, native, native:N, auto, auto:S, detail,
    /// detail:N, detail:N:B:T).
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "squash,native,auto,detail"
    )]
    pub frames: Vec<FramePolicy>,
    /// The large maps: tune, eval or held-out.
    #[arg(long, default_value = "held-out")]
    pub sets: FrameSets,
    /// Maps per size of the held-out sample; queries per street-map size and maps per
    /// `large-*` set of the collections.
    #[arg(long, default_value_t = 30)]
    pub maps: usize,
    /// Seeds per planner and problem.
    #[arg(long, default_value_t = 3)]
    pub seeds: u64,
    /// The held-out sample's first seed (its 1024 maps start 1 000 later; `--sets held-out`
    /// only). Nothing checks it against the seeds other sets use: choose one they do not
    /// (see [`FIRST_SEED`]).
    #[arg(long, default_value_t = FIRST_SEED)]
    pub first_seed: u64,
    /// The script that runs this, named beside the command in the output.
    #[arg(long)]
    pub made_by: Option<String>,
    /// Output folder for frames-{sets}.md and .json (frames-held-out-{first seed} for a
    /// held-out sample from another first seed).
    #[arg(long, default_value = "docs/results/frames")]
    pub out: PathBuf,
}

/// A held-out large sample: `maps` synthetic family maps at 512 and at 1024 cells a side
/// (the families in turn, margin 2), seeds `first_seed` and `first_seed` + 1 000 on.
pub fn held_out_large(maps: usize, first_seed: u64) -> Result<Vec<SetProblem>, Failure> {
    let mut out = large_family_problems(512, first_seed, maps)?;
    out.extend(large_family_problems(1024, first_seed + 1_000, maps)?);
    Ok(out)
}

/// The problems of `sets`: every set whose maps are larger than 224.
fn large_problems(
    sets: FrameSets,
    maps: usize,
    first_seed: u64,
) -> Result<Vec<SetProblem>, Failure> {
    let collection = match sets {
        FrameSets::HeldOut => return held_out_large(maps, first_seed),
        FrameSets::Tune => Collection::Tune,
        FrameSets::Eval => Collection::Eval,
    };
    Ok(collection_problems(collection, maps, maps)?
        .into_iter()
        .filter(is_large)
        .collect())
}

/// Whether a collection's problem is one of its large maps (`movingai-*`, `large-*`).
pub(crate) fn is_large(p: &SetProblem) -> bool {
    p.set.starts_with("movingai") || p.set.starts_with("large-")
}

/// The share of `problems` that `predictor` frames at a finer scale than squashing would.
fn native_share(predictor: &Predictor, problems: &[&SetProblem]) -> Option<f64> {
    let native = problems
        .iter()
        .filter(|p| {
            let grid = p.posed.planning();
            let q = &p.posed.query;
            let frame = predictor.frame_for(grid, &q.start, &q.goal);
            frame.scale() < cnrrt::predict::ModelFrame::new(grid.width(), grid.height()).scale()
        })
        .count();
    (!problems.is_empty()).then(|| native as f64 / problems.len() as f64)
}

/// Writes the frame-policy table of `model` on `large` to `md` and returns its runs and
/// coverage per policy (the `frames` object of the JSON).
pub(crate) fn frame_policy_table(
    md: &mut String,
    model: &Path,
    frames: &[FramePolicy],
    large: &[SetProblem],
    seeds: u64,
) -> Result<serde_json::Value, Failure> {
    let variants: Vec<Variant> = vec![
        Variant::new(PlannerKind::ConvexNeuralRrtStar, Profile::Paper),
        Variant::new(PlannerKind::ConvexNeuralRrtStar, Profile::Practical),
        Variant::new(PlannerKind::NeuralRrtStar, Profile::Practical),
        Variant::new(PlannerKind::NeuralInformedRrtStar, Profile::Practical),
    ];
    write!(
        md,
        "| frame | set | waypoint recall | run natively | inference (ms, median) |"
    )?;
    for v in &variants {
        write!(md, " {}: success |", v.label)?;
    }
    writeln!(md, " convex-neural-rrt-star (practical): length / LTA* |")?;
    writeln!(
        md,
        "|---|---|---|---|---|{}---|",
        "---|".repeat(variants.len())
    )?;
    let sets = super::guidance::sets_of(large);
    let mut json = serde_json::Map::new();
    for &frame in frames {
        let predictor = Predictor::load(model)?.with_frame_policy(frame);
        let bar =
            cnrrt_dataset::progress_bar(large.len() * variants.len() * seeds as usize, "runs");
        let result = run_reliability(
            large,
            &variants,
            seeds,
            &predictor,
            MaskSource::Model,
            |d| bar.set_position(d as u64),
        )?;
        bar.finish_and_clear();
        for set in &sets {
            let here = |s: &str| s == set;
            let inference = median(
                (result.runs.iter())
                    .filter(|r| &r.set == set && r.variant == variants[0].label)
                    .filter_map(|r| r.inference_s)
                    .map(|s| 1e3 * s)
                    .collect(),
            );
            let in_set: Vec<&SetProblem> = large.iter().filter(|p| &p.set == set).collect();
            write!(
                md,
                "| {frame} | {set} | {} | {} | {} |",
                fmt_value(recall_of(&result.coverage, |c| &c.set == set), 3),
                match native_share(&predictor, &in_set) {
                    Some(share) => format!("{:.0} %", 100.0 * share),
                    None => "–".into(),
                },
                fmt_value(inference, 1)
            )?;
            for v in &variants {
                let (s, _) = super::guidance::outcome(&result, &v.label, here);
                write!(md, " {:.1}% |", 100.0 * s)?;
            }
            let (_, ratio) = super::guidance::outcome(&result, &variants[1].label, here);
            writeln!(md, " {} |", fmt_value(ratio, 4))?;
        }
        json.insert(
            frame.to_string(),
            serde_json::json!({ "runs": result.runs, "coverage": result.coverage }),
        );
    }
    Ok(serde_json::Value::Object(json))
}

/// Runs the policies on the chosen large maps and writes frames-{sets}.md and .json
/// (frames-held-out-{first seed} for a held-out sample from another first seed).
pub fn frames(args: FramesArgs) -> Result<(), Failure> {
    if args.maps == 0 || args.seeds == 0 || args.frames.is_empty() {
        return Err(format!(
            "--maps {} --seeds {} with {} frame policies: expected at least 1 map, 1 seed and \
             1 policy",
            args.maps,
            args.seeds,
            args.frames.len()
        )
        .into());
    }
    if args.sets == FrameSets::HeldOut
        && (args.maps > 1_000 || args.first_seed.checked_add(2_000).is_none())
    {
        return Err(format!(
            "--maps {} --first-seed {}: expected at most 1000 maps (the held-out 1024 maps \
             start 1000 seeds after the 512 ones) and a first seed below {}",
            args.maps,
            args.first_seed,
            u64::MAX - 2_000
        )
        .into());
    }
    let large = large_problems(args.sets, args.maps, args.first_seed)?;
    let frames: Vec<String> = args.frames.iter().map(|f| f.to_string()).collect();
    let mut command = format!(
        "cargo run --release -p cnrrt-bench -- frames --model {} --frames {} --sets {} --maps {} --seeds {}",
        args.model.display(),
        frames.join(","),
        args.sets,
        args.maps,
        args.seeds
    );
    if args.sets == FrameSets::HeldOut && args.first_seed != FIRST_SEED {
        command.push_str(&format!(" --first-seed {}", args.first_seed));
    }
    if let Some(script) = &args.made_by {
        command.push_str(&format!(" --made-by {script}"));
    }
    command.push_str(&format!(" --out {}", args.out.display()));
    let maker = match &args.made_by {
        Some(script) => format!(" (`{script}` runs this)"),
        None => String::new(),
    };
    let describe = match args.sets {
        FrameSets::Tune => format!(
            "The tuning collection's large maps, for choosing: generated 224 planning grids scaled up 1×, 2× and 4× (`movingai-256`, `-512`, `-1024`, named after the street maps they stand in for: 224, 448 and 896 cells a side, margin 0) and synthetic family maps drawn at 448 and 896 cells a side (`large-*`, margin 2); {} of each",
            args.maps
        ),
        FrameSets::Eval => format!(
            "The evaluation collection's large maps: the Berlin street maps of `fixtures/movingai` at 256, 512 and 1024, their {} longest queries each (margin 0; Berlin is a training city: the dataset crops 224 × 224 windows from these maps), and `large-896`, {} synthetic family maps of seeds 86 000 on (margin 2)",
            args.maps, args.maps
        ),
        FrameSets::HeldOut => format!(
            "A held-out sample: {} synthetic family maps (thin walls, mazes, curved obstacles, rooms, in turn) drawn at 512 and at 1024 cells a side, seeds {}+ and {}+, which no dataset, tuning set or committed file uses (margin 2)",
            args.maps,
            args.first_seed,
            args.first_seed + 1_000
        ),
    };
    let mut md = String::new();
    writeln!(
        md,
        "# Frame policies for maps larger than 224 ({})\n\nRegenerate: `{command}`{maker}.\n\nMachine: {}.\n",
        args.sets,
        provenance()
    )?;
    writeln!(
        md,
        "{describe}. The model is `{}`. {} seeds per planner and problem. Waypoint recall: the share of LTA* intermediate waypoints inside the waypoint region at threshold 0.5. Run natively: the share of queries the policy framed at a finer scale than squashing into 224 × 224. Inference: the median per query (a frame size's first run includes optimising the plan for it). Neural RRT* and Neural Informed RRT* use the path region, Convex-Neural RRT* the waypoint region; length / LTA* over successful runs.\n",
        args.model.display(),
        args.seeds
    )?;
    let runs = frame_policy_table(&mut md, &args.model, &args.frames, &large, args.seeds)?;
    let json = serde_json::json!({
        "command": command,
        "provenance": provenance(),
        "frames": runs,
    });
    let stem = match args.sets {
        FrameSets::HeldOut if args.first_seed != FIRST_SEED => {
            format!("frames-held-out-{}", args.first_seed)
        }
        sets => format!("frames-{sets}"),
    };
    save(&args.out, &format!("{stem}.md"), &md)?;
    save(
        &args.out,
        &format!("{stem}.json"),
        serde_json::to_string(&json)?,
    )?;
    print!("{md}");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_sets_parse_and_print() {
        for sets in [FrameSets::Tune, FrameSets::Eval, FrameSets::HeldOut] {
            assert_eq!(sets.to_string().parse::<FrameSets>(), Ok(sets));
        }
        assert!("heldout".parse::<FrameSets>().is_err());
    }

    #[test]
    fn the_held_out_large_sample_has_both_sizes_and_distinct_maps() {
        let problems = held_out_large(4, FIRST_SEED).unwrap();
        for (set, side) in [("large-512", 512), ("large-1024", 1024)] {
            let here: Vec<_> = problems.iter().filter(|p| p.set == set).collect();
            assert_eq!(here.len(), 4, "{set}");
            for p in &here {
                let grid = p.posed.planning();
                assert_eq!((grid.width(), grid.height()), (side, side), "{}", p.name);
            }
            crate::reliability::assert_distinct_maps(here);
        }
    }
}
