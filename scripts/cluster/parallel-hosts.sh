#!/usr/bin/env bash
# A campaign of `rmdf fuzz` over a list of hosts with GNU parallel: M shards, each run on some
# host (over ssh; ':' is this machine) into its own file, brought back and merged.
#
#   bash scripts/cluster/parallel-hosts.sh M DIR HOSTS fuzz options...
#   bash scripts/cluster/parallel-hosts.sh 64 campaign-1 2/node1,2/node2,: --cases 10000000 --seed 1
#
# HOSTS is GNU parallel's --sshlogin list ("N/host" runs N shards at a time there).  Every host
# needs rmdf on its PATH (or RMDF=/same/path/on/every/host).  A shard that fails is run again
# (--retries 3) and resumes its own file; the merge (fuzz-merge) fails with exit 9 naming the
# shards still missing.  The one-liner it runs:
#
#   parallel --sshlogin HOSTS --return DIR/shard-{}-of-M.jsonl --cleanup \
#     rmdf fuzz OPTIONS --shard {}/M --resume --out DIR/shard-{}-of-M.jsonl ::: $(seq 0 $((M-1)))
set -euo pipefail
[ $# -ge 3 ] || { sed -n '2,14p' "$0" >&2; exit 2; }
m=$1
dir=$2
hosts=$3
shift 3
rmdf=${RMDF:-rmdf}
mkdir -p "$dir"
quoted=$(printf '%q ' "$@")
parallel --will-cite --sshlogin "$hosts" --retries 3 --halt never --return "$dir/shard-{}-of-$m.jsonl" --cleanup \
    --workdir . "mkdir -p '$dir' && $rmdf fuzz $quoted --shard {}/$m --resume --out '$dir/shard-{}-of-$m.jsonl'" ::: $(seq 0 $((m - 1))) || true
"$rmdf" fuzz-merge "$dir"/shard-*-of-"$m".jsonl -o "$dir/campaign.jsonl"
