#!/usr/bin/env bash
# A grf-experiment batch over ssh hosts with GNU parallel, no shared filesystem needed: the
# hosts take shards 1..N as they become free (each into its own copy of OUT), then every
# host's OUT is copied back here with rsync and merged (experiments/CLUSTER.md).
#
#   experiments/cluster/parallel-ssh.sh EXPERIMENT.yaml OUT N HOST[,HOST...]
#   e.g. experiments/cluster/parallel-ssh.sh experiments/fig3-segregation.yaml runs/fig3 12 host1,host2,host3
#
# Run it from the repository root. Every host needs the repository at GRF_REMOTE_ROOT (default
# grf-swarm, relative to its home) with the same build (the same binary and libm: runs are then
# bit for bit the same whichever host ran them); EXPERIMENT.yaml and OUT are relative paths,
# taken from the repository root here and there. N a few times the number of hosts balances the
# load. Rerunning the script skips every finished run.
set -euo pipefail
usage="usage: $0 EXPERIMENT.yaml OUT N HOST[,HOST...]"
experiment=${1:?$usage}
out=${2:?$usage}
shards=${3:?$usage}
hosts=${4:?$usage}
remote_root=${GRF_REMOTE_ROOT:-grf-swarm}
jobs=${GRF_JOBS:-2}  # runs in parallel within a shard (one thread each)
runner=build/experiments/grf-experiment

mkdir -p "$out"
# -j1: one shard at a time per host, each using GRF_JOBS threads.
status=0
seq 1 "$shards" | parallel -S "$hosts" -j1 --tag --joblog "$out.joblog" \
  "cd $remote_root && $runner $experiment --out $out --jobs $jobs --quiet --shard {}/$shards" || status=$?

# The shards write disjoint files (their runs and OUT/batches/shard-K-of-N-<host>-<pid>.json),
# so copying every host's OUT into one folder loses nothing.
IFS=, read -ra host_list <<<"$hosts"
for host in "${host_list[@]}"; do
  # A host that ran no shard has no OUT: the merge below names what is missing, if anything.
  rsync -a --exclude '*.partial' "$host:$remote_root/$out/" "$out/" || echo "$0: nothing copied from $host" >&2
done

# Exits 3, naming the missing runs, if a shard did not finish: run this script again.
"$runner" "$experiment" --aggregate-only --out "$out"
if [ "$status" -ne 0 ]; then
  echo "$0: some shards failed (see $out.joblog); every run is there all the same" >&2
fi
