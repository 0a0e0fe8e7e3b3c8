#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Adds libFuzzer runs to a JSON record (docs/fuzzing.json), from the logs scripts/fuzz.sh
writes (build-fuzz/fuzz-TARGET.log, run with -print_final_stats=1).

    scripts/fuzz_report.py --json docs/fuzzing.json build-fuzz/fuzz-CommandLine.log ...

Per run: the target, the seconds and executions libFuzzer reports ("Done N runs in S
second(s)", stat::number_of_executed_units), executions per second, new corpus units, peak
RSS, the corpus size in the log's last status line, whether the log holds a crash, leak,
sanitizer or out-of-memory report, the log's date and the machine's load average now.  A run
already recorded (same target and log date) is replaced.  docs/robustness.md's fuzzing table
cites the file; scripts/check_docs_numbers.py checks it against the page.
"""
import argparse
import datetime
import json
import os
import pathlib
import re
import sys

FINDING = re.compile(r"ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:|"
                     r"deadly signal|out-of-memory|SUMMARY: ")


def parse(log):
    text = pathlib.Path(log).read_text(errors="replace")
    target = re.sub(r"^fuzz-|\.log$", "", os.path.basename(log))
    done = re.findall(r"Done (\d+) runs in (\d+) second", text)
    stats = dict(re.findall(r"^stat::(\w+):\s*(\d+)", text, re.M))
    corpus = re.findall(r"corp: (\d+)/", text)
    if not done and "number_of_executed_units" not in stats:
        raise ValueError("%s: no final statistics (did the run finish?)" % log)
    runs, seconds = (int(done[-1][0]), int(done[-1][1])) if done else (None, None)
    executions = int(stats.get("number_of_executed_units", runs or 0))
    findings = sorted(set(m.group(0).strip() for m in FINDING.finditer(text)))
    when = datetime.datetime.fromtimestamp(os.path.getmtime(log), datetime.timezone.utc)
    return {
        "target": target,
        "seconds": seconds,
        "executions": executions,
        "executions_per_second": round(executions / seconds, 1) if seconds else None,
        "new_units": int(stats.get("new_units_added", 0)),
        "peak_rss_mb": int(stats.get("peak_rss_mb", 0)),
        "corpus_inputs": int(corpus[-1]) if corpus else None,
        "findings": findings,
        "log_date": when.strftime("%Y-%m-%d %H:%M UTC"),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--json", required=True, help="the record to update")
    parser.add_argument("--note", default="", help="a note for these runs (e.g. the load)")
    parser.add_argument("logs", nargs="+")
    args = parser.parse_args()
    record = {"runs": []}
    if os.path.exists(args.json):
        record = json.loads(pathlib.Path(args.json).read_text())
    load = os.getloadavg()[0]
    for log in args.logs:
        try:
            run = parse(log)
        except (OSError, ValueError) as error:
            print("fuzz_report: %s" % error, file=sys.stderr)
            return 1
        run["load_average_at_report"] = round(load, 1)
        if args.note:
            run["note"] = args.note
        record["runs"] = [r for r in record["runs"]
                          if (r["target"], r["log_date"]) != (run["target"], run["log_date"])]
        record["runs"].append(run)
        print("%s: %s s, %s executions, %s corpus inputs, findings: %s" % (
            run["target"], run["seconds"], run["executions"], run["corpus_inputs"],
            ", ".join(run["findings"]) or "none"))
    totals = {}
    for r in record["runs"]:
        t = totals.setdefault(r["target"], {"seconds": 0, "executions": 0, "runs": 0})
        t["seconds"] += r["seconds"] or 0
        t["executions"] += r["executions"]
        t["runs"] += 1
    record["totals"] = totals
    pathlib.Path(args.json).write_text(json.dumps(record, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
