#!/usr/bin/env bash
# Submits a campaign of `rmdf fuzz` to Slurm: an array of M tasks (scripts/cluster/rmdf-fuzz.sbatch)
# and a merge job that runs when every task has ended (afterany): it merges the shards into
# DIR/campaign.jsonl with `rmdf fuzz-merge`, which fails (exit 9, DIR/merge.txt says which shard)
# when a case is missing, and writes DIR/report.txt and DIR/report.html.
#
#   bash scripts/cluster/submit-slurm.sh M DIR [sbatch options --] fuzz options...
#   bash scripts/cluster/submit-slurm.sh 64 campaign-1 --partition=long -- --cases 10000000 --seed 1
#
# Prints the two job ids ("array JOB" and "merge JOB").  RMDF: the rmdf binary (default: rmdf on PATH).
set -euo pipefail
[ $# -ge 2 ] || { sed -n '2,11p' "$0" >&2; exit 2; }
m=$1
dir=$(realpath -m "$2")
shift 2
sbatch_opts=()
if printf '%s\n' "$@" | grep -qx -- '--'; then
    while [ "$1" != "--" ]; do sbatch_opts+=("$1"); shift; done
    shift
fi
here=$(cd "$(dirname "$0")" && pwd)
rmdf=$(command -v "${RMDF:-rmdf}" || true)
[ -n "$rmdf" ] || { echo "submit-slurm.sh: no rmdf binary (set RMDF=/path/to/rmdf)" >&2; exit 2; }
mkdir -p "$dir"
array=$(RMDF=$rmdf RMDF_CAMPAIGN=$dir sbatch --parsable "${sbatch_opts[@]}" --array=0-$((m - 1)) \
    --output="$dir/task-%a.log" "$here/rmdf-fuzz.sbatch" "$@")
merge=$(sbatch --parsable "${sbatch_opts[@]}" --job-name=rmdf-fuzz-merge --dependency=afterany:"${array%%;*}" \
    --output="$dir/merge.log" --wrap="'$rmdf' fuzz-merge '$dir'/shard-*-of-$m.jsonl -o '$dir/campaign.jsonl' 2>'$dir/merge.txt' && '$rmdf' fuzz-report '$dir/campaign.jsonl' --html '$dir/report.html' >'$dir/report.txt'")
echo "array ${array%%;*}"
echo "merge ${merge%%;*}"
