#!/usr/bin/env python3
"""Prints the Markdown table of the last fuzz runs from fuzz/logs/*.log (written by
fuzz/run-all.sh): executions, time, coverage, corpus, crashes."""
import re
import sys
from pathlib import Path

logs = Path(__file__).resolve().parent / "logs"
artifacts = Path(__file__).resolve().parent / "artifacts"
print("| target | executions | seconds | exec/s | coverage (edges) | features | corpus | peak RSS | crashes |")
print("|---|---|---|---|---|---|---|---|---|")
for log in sorted(logs.glob("*.log")):
    text = log.read_text(errors="replace")
    done = re.search(r"Done (\d+) runs in (\d+) second", text)
    final = re.findall(r"cov: (\d+) ft: (\d+) corp: (\d+)/(\S+)", text)
    rate = re.search(r"stat::average_exec_per_sec:\s+(\d+)", text)
    rss = re.search(r"stat::peak_rss_mb:\s+(\d+)", text)
    crashes = [p.name for p in (artifacts / log.stem).glob("*") if not p.name.startswith(".")]
    if not done or not final:
        print(f"| {log.stem} | (unfinished) | | | | | | | |")
        continue
    cov, ft, corp, size = final[-1]
    print(f"| {log.stem} | {int(done[1]):,} | {done[2]} | {rate[1] if rate else ''} | {cov} | {ft} "
          f"| {corp} inputs, {size} | {rss[1] + ' MB' if rss else ''} | {len(crashes)} |")
    if "panicked" in text or "deadly signal" in text:
        print(f"<!-- {log.stem}: the log reports a crash -->", file=sys.stderr)
