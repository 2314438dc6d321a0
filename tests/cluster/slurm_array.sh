#!/usr/bin/env bash
# Issue 17, Slurm: a single-node Slurm on this machine runs a 400-case campaign as a 4-task job
# array (scripts/cluster/submit-slurm.sh) and its merge job; the merge must equal the unsharded
# run case for case (timings aside).  A shard missing, doubled, or of another seed is reported
# by fuzz-merge.  A task stopped the way Slurm stops it (SIGTERM to the batch step) keeps its
# lines, says so, and a resubmission resumes it to the same result.  The daemons it starts are
# stopped on exit.
# usage: slurm_array.sh RMDF SOURCE_DIR SCRATCH
set -euo pipefail
rmdf=$(realpath "$1")
src=$(realpath "$2")
dir=$3
if [ "$(id -u)" -ne 0 ]; then
    echo "SKIP: a private Slurm needs root"
    exit 77
fi
for c in munged slurmctld slurmd sbatch squeue scancel; do
    command -v "$c" >/dev/null || { echo "FAIL: $c not installed (scripts/setup.sh installs munge, slurmctld, slurmd, slurm-client)"; exit 1; }
done
rm -rf "$dir"
mkdir -p "$dir"
# shellcheck source=slurm_cluster.sh
source "$(dirname "$0")/slurm_cluster.sh"
trap slurm_cluster_stop EXIT
slurm_cluster_start "$dir/slurm"
fail() { echo "FAIL: $*" >&2; tail -n 30 "$dir"/slurm/log/*.log >&2 || true; exit 1; }

wait_gone() {  # JOB...: until squeue lists none of them
    local i
    for i in $(seq 1 900); do
        [ -z "$(squeue -h -j "$(IFS=,; echo "$*")" 2>/dev/null)" ] && return 0
        sleep 0.4
    done
    fail "jobs $* still queued after 360 s: $(squeue)"
}

same_cases() {  # A B: the same cases with the same results (timings and shard aside)
    python3 - "$1" "$2" <<'PY'
import json, sys
def load(p):
    out = {}
    for l in open(p):
        j = json.loads(l)
        j.pop("seconds", None); j.pop("shard", None)
        assert j["case"] not in out, f"{p}: case {j['case']} twice"
        out[j["case"]] = j
    return out
a, b = load(sys.argv[1]), load(sys.argv[2])
assert a.keys() == b.keys(), f"different cases: {sorted(a.keys() ^ b.keys())[:10]}"
bad = [k for k in a if a[k] != b[k]]
assert not bad, f"cases {bad[:10]} differ"
print(f"{len(a)} cases equal")
PY
}

# ---- the array and its merge
camp=$dir/campaign
jobs=$(RMDF=$rmdf bash "$src/scripts/cluster/submit-slurm.sh" 4 "$camp" --cpus-per-task=1 -- --cases 400 --seed 13)
echo "$jobs"
array=$(echo "$jobs" | awk '/^array/ {print $2}')
merge=$(echo "$jobs" | awk '/^merge/ {print $2}')
wait_gone "$array" "$merge"
[ -f "$camp/campaign.jsonl" ] || fail "no merged campaign: $(cat "$camp/merge.txt" "$camp/merge.log" "$camp"/task-*.log 2>/dev/null)"
grep -q "complete: every case 0..399 exactly once" "$camp/merge.txt" || fail "merge: $(cat "$camp/merge.txt")"
grep -q "shards 0/4 1/4 2/4 3/4" "$camp/merge.txt" || fail "merge: $(cat "$camp/merge.txt")"
[ -s "$camp/report.txt" ] && [ -s "$camp/report.html" ] || fail "no report"
"$rmdf" fuzz --cases 400 --seed 13 --jobs 2 --out "$dir/unsharded.jsonl"
same_cases "$camp/campaign.jsonl" "$dir/unsharded.jsonl" || fail "the merged campaign differs from the unsharded run"
python3 -c "
import json, sys
c = [json.loads(l)['case'] for l in open('$camp/campaign.jsonl')]
assert c == list(range(400)), 'not in case order'"

# ---- a shard missing, doubled, of another seed
rc=0
"$rmdf" fuzz-merge "$camp"/shard-{0,1,3}-of-4.jsonl -o "$dir/m.jsonl" 2>"$dir/missing.txt" || rc=$?
[ "$rc" -eq 9 ] || fail "a missing shard: exit $rc, expected 9"
grep -q "shard 2/4: 100 of its 100 cases missing" "$dir/missing.txt" || fail "missing shard not named: $(cat "$dir/missing.txt")"
[ ! -e "$dir/m.jsonl" ] || fail "a merge written for an incomplete campaign"
"$rmdf" fuzz-merge "$camp"/shard-{0,1,2,3,1}-of-4.jsonl -o "$dir/doubled.jsonl" 2>"$dir/doubled.txt" || fail "doubled shard: $(cat "$dir/doubled.txt")"
grep -q "100 repeated lines with identical results dropped" "$dir/doubled.txt" || fail "doubled shard not reported: $(cat "$dir/doubled.txt")"
cmp -s "$dir/doubled.jsonl" "$camp/campaign.jsonl" || fail "the merge with a doubled shard differs"
"$rmdf" fuzz --cases 400 --seed 14 --shard 2/4 --out "$dir/seed14.jsonl"
rc=0
"$rmdf" fuzz-merge "$camp"/shard-{0,1,3}-of-4.jsonl "$dir/seed14.jsonl" -o "$dir/m.jsonl" 2>"$dir/foreign.txt" || rc=$?
[ "$rc" -eq 9 ] && grep -q "another campaign (seed 14, not 13)" "$dir/foreign.txt" || fail "another seed: exit $rc, $(cat "$dir/foreign.txt")"
rc=0
"$rmdf" fuzz-report "$camp"/shard-{0,1,3}-of-4.jsonl >"$dir/report-missing.txt" 2>/dev/null || rc=$?
[ "$rc" -eq 9 ] && grep -q "INCOMPLETE: 100 of 400 cases missing" "$dir/report-missing.txt" || fail "fuzz-report of a missing shard: exit $rc"

# ---- a task stopped as Slurm stops it, then resubmitted
pre=$dir/preempted
mkdir -p "$pre"
job=$(RMDF=$rmdf RMDF_CAMPAIGN=$pre sbatch --parsable --cpus-per-task=2 --array=0-0 --output="$pre/task.log" \
    "$src/scripts/cluster/rmdf-fuzz.sbatch" --cases 1000 --seed 17)
for i in $(seq 1 600); do
    [ -s "$pre/shard-0-of-1.jsonl" ] && [ "$(wc -l < "$pre/shard-0-of-1.jsonl")" -ge 20 ] && break
    sleep 0.2
done
scancel --batch --signal=TERM "$job"
wait_gone "$job"
grep -q "interrupted by SIGTERM" "$pre/task.log" || fail "the stopped task did not say so: $(cat "$pre/task.log")"
n=$(wc -l < "$pre/shard-0-of-1.jsonl")
[ "$n" -lt 1000 ] || fail "SIGTERM did not stop the task"
echo "task stopped by SIGTERM with $n of 1000 cases"
job=$(RMDF=$rmdf RMDF_CAMPAIGN=$pre sbatch --parsable --cpus-per-task=2 --array=0-0 --output="$pre/task.log" \
    "$src/scripts/cluster/rmdf-fuzz.sbatch" --cases 1000 --seed 17)
wait_gone "$job"
"$rmdf" fuzz-merge "$pre/shard-0-of-1.jsonl" -o "$pre/merged.jsonl" 2>"$pre/merge.txt" || fail "resumed task: $(cat "$pre/merge.txt")"
"$rmdf" fuzz --cases 1000 --seed 17 --jobs 2 --out "$dir/unsharded17.jsonl"
same_cases "$pre/merged.jsonl" "$dir/unsharded17.jsonl" || fail "the resumed task differs from an uninterrupted run"
echo "PASS"
