#!/usr/bin/env bash
# A real Slurm, not a mock (issue 8 §5): starts a single-node cluster under a temporary
# folder (its own munge key and socket, ports on localhost), runs a small map as an array
# job from the script `stickslip map --slurm-script` prints, merges the shards and compares
# map.json, map.csv and map.png with a single-process run, byte for byte; then the same for a
# small ensemble (an uncertain plant), and a shard given twice is named. The daemons are
# stopped by their pids however the test ends.
#
# Usage: slurm_cluster_test.sh STICKSLIP_BINARY FIXTURE_DIR
# Exits 77 (the test's SKIP_RETURN_CODE) when not root or Slurm/munge are not installed.
set -euo pipefail
exe=$(realpath "$1")
fixtures=$(realpath "$2")
export PATH="$PATH:/usr/sbin:/sbin"

skip() {
    echo "SKIPPED: $*"
    exit 77
}
[ "$(id -u)" -eq 0 ] || skip "starting slurmd needs root (CI runs .ci/run as root)"
for tool in munged mungekey slurmctld slurmd sbatch sinfo squeue scancel; do
    command -v "$tool" > /dev/null ||
        skip "$tool is not installed (.ci/deps test installs slurmctld slurmd slurm-client munge)"
done

tmp=$(mktemp -d /tmp/stickslip-slurm.XXXXXX)
chmod 755 "$tmp"  # munged refuses folders others may write to; 0700 is fine too, 755 lets slurmd read
pids=()
ctld_pid=""
cleanup() {
    local status=$?
    set +e
    # Jobs first, so no slurmstepd outlives its slurmd; then the daemons, by their pids.
    # (Only while the controller lives: the clients would retry a dead one for minutes.)
    if [ -n "$ctld_pid" ] && kill -0 "$ctld_pid" 2> /dev/null; then
        timeout 5 scancel --quiet --full --user=root 2> /dev/null
        for _ in $(seq 50); do
            [ -z "$(timeout 2 squeue -h -o %i 2> /dev/null)" ] && break
            sleep 0.2
        done
    fi
    for pid in "${pids[@]}"; do kill -TERM "$pid" 2> /dev/null; done
    for pid in "${pids[@]}"; do
        for _ in $(seq 50); do
            kill -0 "$pid" 2> /dev/null || break
            sleep 0.1
        done
        kill -KILL "$pid" 2> /dev/null
        wait "$pid" 2> /dev/null
    done
    if [ "$status" -ne 0 ] && [ "$status" -ne 77 ]; then
        for log in "$tmp"/*.log "$tmp"/cluster/slurm-*.out; do
            [ -f "$log" ] || continue
            echo "---- $log (last lines)"
            tail -n 20 "$log"
        done
    fi
    rm -rf "$tmp"
    exit "$status"
}
trap cleanup EXIT

# Two ports nobody listens on (a connect that fails means free).
free_port() {
    local port
    while :; do
        port=$((20000 + RANDOM % 40000))
        if ! (exec 3<> "/dev/tcp/127.0.0.1/$port") 2> /dev/null; then
            echo "$port"
            return
        fi
    done
}
ctld_port=$(free_port)
slurmd_port=$(free_port)
while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port=$(free_port); done

host=$(uname -n)
host=${host%%.*}  # the short name slurmd looks itself up by
# Each task asks for 2 CPUs: with 6 all three tasks would fit at once, so only the throttle
# (%2) holds them to two. config_overrides makes slurmd claim them on a smaller machine.
cpus=$(nproc)
[ "$cpus" -ge 6 ] || cpus=6
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool"
chmod 700 "$tmp/munge"

# munge: own key, socket, pid, log and seed files.
mungekey --create --keyfile="$tmp/munge/munge.key" --bits=1024
chmod 600 "$tmp/munge/munge.key"
socket="$tmp/munge/munge.socket"
# Each daemon in a session of its own (setsid, no fork: $! stays its pid), so a Ctrl-C of
# the test reaches sbatch and this script but not the daemons: cleanup stops them in order.
setsid munged --foreground --force --socket="$socket" --key-file="$tmp/munge/munge.key" \
    --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/munged.log" --seed-file="$tmp/munge/munged.seed" \
    > "$tmp/munged.out" 2>&1 &
pids+=($!)
export MUNGE_SOCKET="$socket"  # read by the munge client library (and munge/unmunge)
for _ in $(seq 50); do
    [ -S "$socket" ] && break
    sleep 0.1
done
[ -S "$socket" ] || { echo "munged did not start"; exit 1; }

export SLURM_CONF="$tmp/slurm.conf"
cat > "$SLURM_CONF" << EOF
ClusterName=stickslip-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
ReturnToService=2
MinJobAge=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

setsid slurmctld -D -i > "$tmp/slurmctld.out" 2>&1 &
ctld_pid=$!
pids+=($!)
setsid slurmd -D > "$tmp/slurmd.out" 2>&1 &
pids+=($!)

start=$SECONDS
state=""
for _ in $(seq 150); do
    state=$(sinfo -h -n "$host" -o %t 2> /dev/null || true)
    [ "$state" = "idle" ] && break
    sleep 0.2
done
[ "$state" = "idle" ] || { echo "node $host is '$state', not idle, after $((SECONDS - start)) s"; exit 1; }
echo "cluster up: node $host idle after $((SECONDS - start)) s (slurmctld port $ctld_port, slurmd port $slurmd_port)"

cp "$fixtures/short.json" "$fixtures/small.json" "$tmp/"
cd "$tmp"
"$exe" map small.json --out single --jobs 2 > /dev/null

"$exe" map small.json --out cluster --slurm-script --shards 3 --throttle 2 > job.sh
grep -q '^#SBATCH --array=0-2%2$' job.sh || { echo "job.sh has no '#SBATCH --array=0-2%2':"; cat job.sh; exit 1; }
start=$SECONDS
# --foreground: sbatch stays in this process group, so a Ctrl-C reaches it.
timeout --foreground 120 sbatch --wait --quiet job.sh || { echo "sbatch --wait failed (exit $?)"; exit 1; }
echo "array job (3 shards, throttle 2) done after $((SECONDS - start)) s"
# The throttle held: never more than 2 tasks at once (the controller's log, in order).
running=0
most=0
while read -r line; do
    case "$line" in
        *"sched: Allocate JobId="* | *"backfill: Started JobId="*) running=$((running + 1)) ;;
        *"_job_complete: JobId="*" done"*) running=$((running - 1)) ;;
    esac
    [ "$running" -le "$most" ] || most=$running
done < "$tmp/slurmctld.log"
grep -E "sched: Allocate|backfill: Started|_job_complete: .* done" "$tmp/slurmctld.log" | sed 's/^/  slurmctld: /'
[ "$most" -le 2 ] || { echo "$most tasks ran at once despite the throttle %2"; exit 1; }
for i in 0 1 2; do
    [ -f "cluster/shards/shard-000$i-of-0003.json" ] || { echo "shard $i of 3 missing"; ls -R cluster; exit 1; }
done

same_as_single() {
    for f in map.json map.csv map.png; do
        cmp "single/$f" "cluster/$f" || { echo "$f: merged shards differ from the single-process run ($1)"; exit 1; }
    done
}
"$exe" map merge cluster > /dev/null
same_as_single "first merge"
echo "merged map.json, map.csv and map.png equal the single-process run byte for byte"

# A lost shard: merge refuses and names it; re-running just that task (a smaller array)
# must cut the map the same way.
rm cluster/shards/shard-0001-of-0003.json
set +e
refusal=$("$exe" map merge cluster 2>&1)
status=$?
set -e
[ "$status" -eq 1 ] || { echo "merge with shard 1 missing exited $status, not 1: $refusal"; exit 1; }
case "$refusal" in *"missing shard indices 1 of 3"*) ;; *) echo "merge did not name shard 1: $refusal"; exit 1 ;; esac
start=$SECONDS
timeout --foreground 120 sbatch --wait --quiet --array=1 job.sh || { echo "sbatch --wait --array=1 failed (exit $?)"; exit 1; }
echo "re-ran shard 1 alone (sbatch --array=1) in $((SECONDS - start)) s"
"$exe" map merge cluster > /dev/null
same_as_single "after re-running shard 1"
echo "Slurm array job, merge, and a re-run shard give the single-process bytes"

# An ensemble (an uncertain plant, 3 cells x 4 samples: 15 runs of 30 s) as an array job:
# the same bytes, and a shard given twice is named.
cp "$fixtures/small-ensemble.json" .
"$exe" map small-ensemble.json --out ens-single --jobs 2 > /dev/null
"$exe" map small-ensemble.json --out ens-cluster --slurm-script --shards 2 > ens.sh
start=$SECONDS
timeout --foreground 120 sbatch --wait --quiet ens.sh || { echo "sbatch --wait ens.sh failed (exit $?)"; exit 1; }
"$exe" map merge ens-cluster > /dev/null
for f in map.json map.csv map.png; do
    cmp "ens-single/$f" "ens-cluster/$f" || { echo "ensemble $f: merged shards differ from the single-process run"; exit 1; }
done
grep -q '"p_stick_slip"' ens-cluster/map.json || { echo "the ensemble's map.json has no p_stick_slip"; exit 1; }
echo "ensemble array job (2 shards) merged to the single-process bytes after $((SECONDS - start)) s"
cp ens-cluster/shards/shard-0000-of-0002.json ens-cluster/shards/shard-0000-of-0002.copy.json
set +e
refusal=$("$exe" map merge ens-cluster 2>&1)
status=$?
set -e
[ "$status" -eq 1 ] || { echo "merge with shard 0 twice exited $status, not 1: $refusal"; exit 1; }
case "$refusal" in *"shard 0 given twice"*) ;; *) echo "merge did not name shard 0 twice: $refusal"; exit 1 ;; esac
echo "PASS: Slurm array jobs of a map and of an ensemble, merge, and a re-run shard give the single-process bytes"
