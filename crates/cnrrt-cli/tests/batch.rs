//! `cnrrt batch` end to end: one line per query with the fields of `cnrrt plan --json`, the
//! same answers as one `cnrrt plan` call per query, `prepare_s` once, clean per-query errors,
//! and the same lines from several threads.
mod common;
use common::{assert_fails, cnrrt, scratch};
use serde_json::Value;

const MAP: &str = "../../fixtures/maps/hard/map1.png";

fn lines(out: &std::process::Output) -> Vec<Value> {
    let stdout = String::from_utf8(out.stdout.clone()).unwrap();
    stdout
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

/// Every field but the times, which differ from run to run, and LTA*'s node count: `batch`
/// prepares the map fully and `plan` lightly, so LTA* runs its prepared search in one and its
/// one-shot search in the other (the same path, other expansions).
fn timeless(mut v: Value) -> Value {
    let o = v.as_object_mut().unwrap();
    o.remove("time_s");
    o.remove("inference_s");
    o.remove("query");
    if o["planner"] == "lta-star" {
        o.remove("iterations");
    }
    v
}

#[test]
fn a_batch_answers_each_query_as_a_plan_call_would() {
    let dir = scratch("batch");
    let queries = dir.join("queries.json");
    // Objects (with a key the batch ignores), a pair, and last a start outside the map.
    let items = [
        ([82.0, 26.0], [206.0, 116.0]),
        ([12.0, 20.0], [200.0, 180.0]),
        ([30.0, 200.0], [190.0, 30.0]),
    ];
    let mut text = String::from("[");
    for (i, (s, g)) in items.iter().enumerate() {
        if i == 1 {
            text += &format!("[[{}, {}], [{}, {}]],", s[0], s[1], g[0], g[1]);
        } else {
            text += &format!(
                "{{\"start\": [{}, {}], \"goal\": [{}, {}], \"margin\": 9}},",
                s[0], s[1], g[0], g[1]
            );
        }
    }
    text += "{\"start\": [-5, 3], \"goal\": [20, 20]}]";
    std::fs::write(&queries, text).unwrap();
    let q = queries.to_str().unwrap();
    for planner in ["lta-star", "rrt-star", "convex-neural-rrt-star"] {
        let common = ["--map", MAP, "--planner", planner, "--seed", "3"];
        let out = cnrrt(&[&["batch", "--scen", q][..], &common[..]].concat());
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let got = lines(&out);
        assert_eq!(got.len(), 1 + items.len() + 1, "{planner}");
        let head = &got[0];
        assert_eq!(head["queries"], 4);
        assert!(head["prepare_s"].as_f64().unwrap() > 0.0);
        assert_eq!(
            head["model_load_s"].is_null(),
            planner != "convex-neural-rrt-star",
            "{head}"
        );
        for (i, (s, g)) in items.iter().enumerate() {
            let (s, g) = (format!("{},{}", s[0], s[1]), format!("{},{}", g[0], g[1]));
            let args = [
                &["plan", "--start", &s, "--goal", &g, "--json"][..],
                &common[..],
            ]
            .concat();
            let single = cnrrt(&args);
            assert!(
                single.status.success(),
                "{}",
                String::from_utf8_lossy(&single.stderr)
            );
            let single = lines(&single).remove(0);
            assert_eq!(got[1 + i]["query"], i);
            assert_eq!(
                timeless(got[1 + i].clone()),
                timeless(single),
                "{planner} query {i}"
            );
        }
        let bad = &got[4];
        assert_eq!(bad["success"], false);
        assert!(bad["error"].as_str().unwrap().contains("start"), "{bad}");
        // Two threads on the one prepared map: the same lines but for the times.
        let threaded =
            cnrrt(&[&["batch", "--scen", q, "--threads", "2"][..], &common[..]].concat());
        assert!(threaded.status.success());
        let threaded = lines(&threaded);
        assert_eq!(threaded[0]["threads"], 2);
        for (a, b) in got.iter().zip(&threaded).skip(1) {
            assert_eq!(timeless(a.clone()), timeless(b.clone()), "{planner}");
        }
    }
}

#[test]
fn a_batch_reads_moving_ai_scenarios_of_its_map_and_refuses_others() {
    let map = "../../fixtures/movingai/Berlin_0_256.map";
    let dir = scratch("batch-scen");
    let scen = dir.join("few.scen");
    let all = std::fs::read_to_string(format!("{map}.scen")).unwrap();
    let few: Vec<&str> = all.lines().take(6).collect();
    std::fs::write(&scen, few.join("\n") + "\n").unwrap();
    let args = [
        "batch",
        "--map",
        map,
        "--scen",
        scen.to_str().unwrap(),
        "--planner",
        "lta-star",
        "--margin",
        "0",
    ];
    let out = cnrrt(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let got = lines(&out);
    assert_eq!(got.len(), 1 + 5);
    for (line, entry) in got[1..].iter().zip(&few[1..]) {
        // Start and goal are the centres of the cells the line names, x first.
        let f: Vec<&str> = entry.split('\t').collect();
        let (start, goal) = (format!("{},{}", f[4], f[5]), format!("{},{}", f[6], f[7]));
        let args = ["plan", "--map", map, "--start", &start, "--goal", &goal];
        let single = cnrrt(
            &[
                &args[..],
                &["--planner", "lta-star", "--margin", "0", "--json"],
            ]
            .concat(),
        );
        assert!(
            single.status.success(),
            "{}",
            String::from_utf8_lossy(&single.stderr)
        );
        assert_eq!(timeless(line.clone()), timeless(lines(&single).remove(0)));
    }
    // The scenarios of another map size.
    let other = "../../fixtures/movingai/Berlin_0_512.map.scen";
    let out = cnrrt(&[
        "batch",
        "--map",
        map,
        "--scen",
        other,
        "--planner",
        "lta-star",
    ]);
    assert_fails(&out, &["512x512", "256x256", "expected"]);
    let out = cnrrt(&[
        "batch",
        "--map",
        map,
        "--scen",
        "/nonexistent.json",
        "--planner",
        "lta-star",
    ]);
    assert_fails(&out, &["/nonexistent.json"]);
    let junk = dir.join("junk.json");
    std::fs::write(&junk, "{\"start\": 1}").unwrap();
    let out = cnrrt(&[
        "batch",
        "--map",
        map,
        "--scen",
        junk.to_str().unwrap(),
        "--planner",
        "lta-star",
    ]);
    assert_fails(&out, &["junk.json", "expected"]);
    let out = cnrrt(&[
        "batch",
        "--map",
        map,
        "--scen",
        scen.to_str().unwrap(),
        "--planner",
        "lta-star",
        "--threads",
        "0",
    ]);
    assert_fails(&out, &["--threads", "expected"]);
}
