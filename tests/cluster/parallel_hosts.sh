#!/usr/bin/env bash
# Issue 17, GNU parallel: the hosts one-liner (scripts/cluster/parallel-hosts.sh), run here on
# the local "host" ':' two shards at a time, gives the unsharded campaign case for case.
# usage: parallel_hosts.sh RMDF SOURCE_DIR SCRATCH
set -euo pipefail
rmdf=$(realpath "$1")
src=$(realpath "$2")
dir=$3
command -v parallel >/dev/null || { echo "FAIL: GNU parallel not installed (scripts/setup.sh installs it)"; exit 1; }
rm -rf "$dir"
mkdir -p "$dir"
cd "$dir"
RMDF=$rmdf bash "$src/scripts/cluster/parallel-hosts.sh" 4 campaign 2/: --cases 400 --seed 13 2>merge.txt || { echo "FAIL: $(cat merge.txt)"; exit 1; }
grep -q "complete: every case 0..399 exactly once" merge.txt || { echo "FAIL: $(cat merge.txt)"; exit 1; }
"$rmdf" fuzz --cases 400 --seed 13 --jobs 2 --out unsharded.jsonl
python3 - campaign/campaign.jsonl unsharded.jsonl <<'PY'
import json, sys
def load(p):
    out = []
    for l in open(p):
        j = json.loads(l)
        j.pop("seconds"); j.pop("shard")
        out.append(j)
    return out
a, b = load(sys.argv[1]), load(sys.argv[2])
assert [x["case"] for x in a] == list(range(400)), "the merge is not every case in order"
assert a == b, "the merged campaign differs from the unsharded run"
print("400 cases equal")
PY
echo PASS
