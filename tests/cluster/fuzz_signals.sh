#!/usr/bin/env bash
# Issue 17, signals: SIGTERM and SIGINT to a `--jobs 2` campaign stop every worker after its
# case in progress, keep every complete line, and exit 8; SIGKILL of the parent stops the
# workers too, and --resume gathers their files; --resume then finishes the campaign with
# every case exactly once, each line what an uninterrupted run writes.
# usage: fuzz_signals.sh RMDF SCRATCH
set -euo pipefail
rmdf=$1
dir=$2
rm -rf "$dir"
mkdir -p "$dir"
out=$dir/campaign.jsonl
args=(fuzz --cases 1500 --seed 21 --jobs 2 --out "$out")
fail() { echo "FAIL: $*" >&2; exit 1; }

lines() { [ -f "$out" ] && wc -l < "$out" || echo 0; }
wait_for_lines() {  # N: until the output holds more than N lines (the campaign is under way)
    local i
    for i in $(seq 1 600); do
        [ "$(lines)" -gt "$1" ] && return 0
        sleep 0.2
    done
    fail "the campaign wrote no lines in 120 s"
}
no_workers_left() {
    local i
    for i in $(seq 1 100); do
        pgrep -f -- "--out $out" >/dev/null || return 0
        sleep 0.2
    done
    fail "worker processes still running: $(pgrep -af -- "--out $out")"
}
distinct_complete_lines() {  # every line is JSON of a distinct case
    python3 - "$out" <<'PY'
import json, sys
cases = [json.loads(l)["case"] for l in open(sys.argv[1])]
assert len(cases) == len(set(cases)), "a case appears twice"
print(len(cases))
PY
}

stop_with() {  # SIGNAL EXTRA-ARGS...: start, let it write, send SIGNAL, check the exit code and the file
    local sig=$1
    shift
    local before
    before=$(lines)
    "$rmdf" "${args[@]}" "$@" 2>"$dir/stderr" &
    local pid=$!
    wait_for_lines $((before + 10))
    kill -"$sig" "$pid"
    local rc=0
    wait "$pid" || rc=$?
    [ "$rc" -eq 8 ] || fail "exit code $rc after SIG$sig, expected 8 (interrupted): $(cat "$dir/stderr")"
    grep -q "interrupted by SIG$sig" "$dir/stderr" || fail "no message naming SIG$sig: $(cat "$dir/stderr")"
    no_workers_left
    ls "$out".part-* >/dev/null 2>&1 && fail "worker files left behind: $(ls "$out".part-*)"
    local n
    n=$(distinct_complete_lines)
    [ "$n" -lt 1500 ] || fail "SIG$sig did not stop the campaign (all $n cases written)"
    [ "$n" -gt "$before" ] || fail "no line kept after SIG$sig"
    echo "SIG$sig: stopped with $n of 1500 cases written, exit 8"
}

stop_with TERM
stop_with INT --resume

# SIGKILL of the parent: the workers stop after their case (their parent is gone) and leave
# their files; --resume gathers them
before=$(lines)
"$rmdf" "${args[@]}" --resume 2>/dev/null &
pid=$!
wait_for_lines $((before + 10))
kill -KILL "$pid"
wait "$pid" 2>/dev/null || true
no_workers_left
"$rmdf" "${args[@]}" --resume 2>"$dir/stderr" || fail "resume after SIGKILL: $(cat "$dir/stderr")"
echo "after SIGKILL and --resume: $(cat "$dir/stderr")"

n=$(distinct_complete_lines)
[ "$n" -eq 1500 ] || fail "after --resume $n cases, expected 1500"
"$rmdf" fuzz-merge "$out" -o "$dir/merged.jsonl" 2>"$dir/merge.txt" || fail "fuzz-merge: $(cat "$dir/merge.txt")"
grep -q "complete: every case 0..1499 exactly once" "$dir/merge.txt" || fail "merge: $(cat "$dir/merge.txt")"

# every line is what an uninterrupted run writes (a sample: shard 0/25 run afresh)
"$rmdf" fuzz --cases 1500 --seed 21 --shard 0/25 --out "$dir/fresh.jsonl"
python3 - "$dir/merged.jsonl" "$dir/fresh.jsonl" <<'PY'
import json, sys
def load(p):
    out = {}
    for l in open(p):
        j = json.loads(l)
        j.pop("seconds"); j.pop("shard")
        out[j["case"]] = j
    return out
merged, fresh = load(sys.argv[1]), load(sys.argv[2])
for k, v in fresh.items():
    assert merged[k] == v, f"case {k} differs from an uninterrupted run"
print(f"{len(fresh)} cases equal to an uninterrupted run")
PY
echo "PASS"
