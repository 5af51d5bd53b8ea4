#!/usr/bin/env bash
# Self-test of the SLURM scripts on one machine: brings up a throw-away single-node SLURM cluster
# (munge + slurmctld + slurmd as plain daemons, no systemd, no cgroups, no accounting), submits a
# small sweep as an array of 4 shards plus the dependent merge job through scripts/slurm/submit.sh
# (-> sweep.sbatch), runs the same sweep on this machine with --jobs 2, and checks that the
# merged sweep.csv equals the single-machine one (wall-time columns dropped). Prints PASS or FAIL
# (exit status 0 or 1) and the time taken; stops the daemons it started.
#
# Usage, as root, from the repo root, after the build (needs build/bogie, or $BOGIE):
#   bash scripts/slurm/selftest.sh
#   BOGIE=/path/to/bogie bash scripts/slurm/selftest.sh
# Installs slurm-wlm and munge with apt-get (Debian 12) if slurmctld is missing, and creates
# /etc/munge/munge.key if missing. Everything else lives in a temporary folder, removed after a
# PASS (kept after a FAIL, or with SELFTEST_KEEP=1). The daemons talk over 127.0.0.1 on ports
# 16817-16818 (not the default ones, so as not to clash with a real slurm on the machine).
# Environment (all optional):
#   BOGIE              bogie binary (default build/bogie)
#   SELFTEST_DIR       work folder, kept (default: a new folder /tmp/bogie-slurm-selftest.*)
#   SELFTEST_SCENARIO  scenario (default examples/scenarios/straight.yaml)
#   SELFTEST_SWEEP     sweep options, one string (default: 5 values of k1, linear critical speed)
#   SELFTEST_SHARDS    array size (default 4)
#   SELFTEST_TIMEOUT   seconds to wait for the jobs (default 1200)
#   SELFTEST_PORT      slurmctld port; slurmd uses the next one (default 16817)
#   SELFTEST_KEEP      1: keep the work folder
set -euo pipefail

export LC_NUMERIC=C  # a dot in $EPOCHREALTIME
t_start=$EPOCHREALTIME
t_install=0
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
if [[ -z ${BOGIE:-} ]]; then
    BOGIE=$repo/build/bogie
elif [[ $BOGIE != /* ]]; then
    BOGIE=$PWD/$BOGIE
fi
cd "$repo"
scenario=${SELFTEST_SCENARIO:-examples/scenarios/straight.yaml}
read -r -a sweep_args <<<"${SELFTEST_SWEEP:---model reference --grid parameters.k1_N_per_m=1500000:500000:3500000 --compute linear-critical-speed --set analysis.speeds_mps=100:0.5:130}"
shards=${SELFTEST_SHARDS:-4}
timeout=${SELFTEST_TIMEOUT:-1200}
port=${SELFTEST_PORT:-16817}

say() { printf 'selftest: %s\n' "$*" >&2; }
indent() { sed "s/^/    /" >&2; }
seconds_since() { awk -v a="$1" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }'; }

work=""
ctld_pid="" slurmd_pid="" munged_pid=""
array_id="" merge_id=""
result=FAIL
timing=""

dump_logs() {  # the daemons' log files (slurmstepd writes to slurmd.log), else their stderr
    local d f
    for d in slurmctld slurmd; do
        f=$work/log/$d.log
        [[ -s $f ]] || f=$work/log/$d.out
        [[ -s $f ]] || continue
        echo "----- tail of $f" >&2
        tail -n 25 "$f" >&2
    done
}

stop_pid() {  # stop_pid PID NAME: TERM, wait up to 10 s, then KILL
    local pid=$1 name=$2 i
    [[ -n $pid ]] && kill -0 "$pid" 2>/dev/null || return 0
    kill "$pid" 2>/dev/null || true
    for ((i = 0; i < 100; i++)); do
        kill -0 "$pid" 2>/dev/null || { say "stopped $name (pid $pid)"; return 0; }
        sleep 0.1
    done
    kill -KILL "$pid" 2>/dev/null || true
    say "killed $name (pid $pid)"
}

cleanup() {
    local rc=$? i
    trap - EXIT INT TERM
    set +e
    if [[ -n $ctld_pid ]] && kill -0 "$ctld_pid" 2>/dev/null && [[ -n $array_id ]]; then
        scancel "$array_id" ${merge_id:+"$merge_id"} 2>/dev/null
        for ((i = 0; i < 50; i++)); do  # let slurmd end the jobs' processes before it stops
            [[ -z $(squeue -h -j "$array_id${merge_id:+,$merge_id}" 2>/dev/null) ]] && break
            sleep 0.2
        done
    fi
    stop_pid "$slurmd_pid" slurmd
    stop_pid "$ctld_pid" slurmctld
    stop_pid "$munged_pid" munged
    if [[ $result == PASS ]]; then rc=0; elif [[ $rc -eq 0 ]]; then rc=1; fi
    if [[ -n $work && -d $work ]]; then
        if [[ $result == PASS && ${SELFTEST_KEEP:-0} != 1 && -z ${SELFTEST_DIR:-} ]]; then
            rm -rf "$work"
        else
            say "work folder kept: $work"
        fi
    fi
    local total excl
    total=$(seconds_since "$t_start")
    excl=$(awk -v t="$total" -v i="$t_install" 'BEGIN { printf "%.1f", t - i }')
    say "time: total ${total} s (install ${t_install} s, without install ${excl} s)${timing}"
    echo "$result"
    exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

fail() {
    say "FAIL: $*"
    exit 1
}

# --- checks and installation ---------------------------------------------------------------
[[ $(id -u) -eq 0 ]] || fail "run as root (it installs packages and starts daemons)"
[[ -x $BOGIE ]] || fail "$BOGIE is not executable: build first (cmake --build build) or set BOGIE"
[[ -f $scenario ]] || fail "no scenario $scenario"
[[ $shards =~ ^[1-9][0-9]*$ ]] || fail "SELFTEST_SHARDS must be a positive integer"

if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null || ! command -v munged >/dev/null; then
    say "installing slurm-wlm and munge (apt-get)"
    t0=$EPOCHREALTIME
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q >&2
    apt-get install -y -q --no-install-recommends slurm-wlm munge >&2
    t_install=$(seconds_since "$t0")
    say "installed in ${t_install} s"
fi
for c in slurmctld slurmd sbatch squeue sinfo scontrol scancel munged munge unmunge; do
    command -v "$c" >/dev/null || fail "$c not found after installing slurm-wlm and munge"
done

work=${SELFTEST_DIR:-$(mktemp -d /tmp/bogie-slurm-selftest.XXXXXX)}
mkdir -p "$work"/{etc,state,spool,log}
work=$(cd "$work" && pwd)
say "work folder $work"

# --- munge ------------------------------------------------------------------------------------
key=/etc/munge/munge.key
if [[ ! -s $key ]]; then
    say "creating $key"
    install -d -o munge -g munge -m 0700 /etc/munge
    if command -v mungekey >/dev/null; then
        mungekey --create --keyfile="$key" --force
    else
        dd if=/dev/urandom of="$key" bs=1024 count=1 status=none
    fi
    chown munge:munge "$key"
    chmod 0400 "$key"
fi
if munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
    say "munged already running"
else
    say "starting munged"
    install -d -o munge -g munge -m 0755 /run/munge
    install -d -o munge -g munge -m 0700 /var/lib/munge /var/log/munge
    rm -f /run/munge/munged.pid
    runuser -u munge -- /usr/sbin/munged
    for ((i = 0; i < 50; i++)); do
        munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && break
        sleep 0.1
    done
    munged_pid=$(cat /run/munge/munged.pid 2>/dev/null || true)
    munge -n | unmunge >/dev/null || fail "munged does not answer (see /var/log/munge/munged.log)"
fi

# --- slurm.conf and daemons -----------------------------------------------------------------
node=$(hostname -s)
cpus=$(nproc)
mem_avail_mb=$(awk '/^MemAvailable:/ { print int($2 / 1024) }' /proc/meminfo)
real_mem=$((mem_avail_mb * 9 / 10))   # a bit below what is free: slurmd drains a node that has less
for p in "$port" $((port + 1)); do
    if (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then
        fail "port $p on 127.0.0.1 is in use (another slurm? set SELFTEST_PORT)"
    fi
done
conf=$work/etc/slurm.conf
cat >"$conf" <<EOF
# Written by scripts/slurm/selftest.sh: a throw-away single-node cluster on 127.0.0.1.
ClusterName=bogie-selftest
SlurmctldHost=${node}(127.0.0.1)
SlurmctldPort=${port}
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=${work}/state
SlurmdSpoolDir=${work}/spool
SlurmctldPidFile=${work}/slurmctld.pid
SlurmdPidFile=${work}/slurmd.pid
SlurmctldLogFile=${work}/log/slurmctld.log
SlurmdLogFile=${work}/log/slurmd.log
# No cgroups (containers): track processes by parent pid, no task binding or confinement.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
MailProg=/bin/true
# Several 1-CPU shards at a time on the node (the default select/linear gives whole nodes).
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
# Start jobs (and dependent jobs) within a second, not after the default delays of up to a minute.
SchedulerParameters=batch_sched_delay=0,sched_interval=1
ReturnToService=2
SlurmdTimeout=60
KillWait=5
# Keep finished jobs in scontrol for an hour: their final state is read from there.
MinJobAge=3600
NodeName=${node} NodeAddr=127.0.0.1 CPUs=${cpus} RealMemory=${real_mem} State=UNKNOWN
PartitionName=selftest Nodes=${node} Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$conf
unset SBATCH_PARTITION SBATCH_ACCOUNT SBATCH_RESERVATION SLURM_JOB_ID

t0=$EPOCHREALTIME
say "starting slurmctld and slurmd (node $node, $cpus CPUs, RealMemory $real_mem MB, port $port)"
slurmctld -D -f "$conf" >"$work/log/slurmctld.out" 2>&1 &  # -D: foreground, pid in $!
ctld_pid=$!
slurmd -D -f "$conf" -N "$node" >"$work/log/slurmd.out" 2>&1 &
slurmd_pid=$!
state=""
for ((i = 0; i < 120; i++)); do
    kill -0 "$ctld_pid" 2>/dev/null || { dump_logs; fail "slurmctld exited"; }
    kill -0 "$slurmd_pid" 2>/dev/null || { dump_logs; fail "slurmd exited"; }
    state=$(sinfo -h -n "$node" -o %T 2>/dev/null || true)
    [[ $state == idle ]] && break
    sleep 0.5
done
if [[ $state != idle ]]; then
    sinfo -N -l >&2 || true
    scontrol show node "$node" >&2 || true
    dump_logs
    fail "node $node not idle after 60 s (state '${state}')"
fi
timing+=", cluster up $(seconds_since "$t0") s"
say "node $node idle:"
sinfo >&2

# --- the sweep on the cluster -----------------------------------------------------------------
t0=$EPOCHREALTIME
ids=$(BOGIE=$BOGIE "$here/submit.sh" "$scenario" "$work/slurm" "$shards" -- "${sweep_args[@]}")
read -r array_id merge_id <<<"$ids"
[[ -n $array_id && -n $merge_id ]] || fail "submit.sh printed '$ids', not two job ids"

finished='^(COMPLETED|FAILED|CANCELLED|TIMEOUT|OUT_OF_MEMORY|NODE_FAIL|PREEMPTED|BOOT_FAIL|DEADLINE)'
last=""
deadline=$((SECONDS + timeout))
while :; do
    queue=$(squeue -h -t all -j "$array_id,$merge_id" -o '%i %T %r' 2>/dev/null | sort -V || true)
    active=$(awk -v f="$finished" '$2 !~ f' <<<"$queue")
    if [[ $queue != "$last" ]]; then
        say "squeue at $(seconds_since "$t0") s:"
        indent <<<"$queue"
        last=$queue
    fi
    [[ -z $active && -n $queue ]] && break
    node_state=$(sinfo -h -n "$node" -o '%T %E' 2>/dev/null || true)
    if [[ $node_state =~ ^(drain|down|fail) ]]; then
        dump_logs
        fail "node $node is ${node_state} (see the logs above)"
    fi
    if ((SECONDS > deadline)); then
        dump_logs
        fail "jobs not finished after $timeout s"
    fi
    sleep 1
done
timing+=", cluster sweep $(seconds_since "$t0") s"

states=$(for id in "$array_id" "$merge_id"; do scontrol show job -o "$id"; done 2>/dev/null |
    sed -n -e 's/^JobId=[0-9]* .*ArrayJobId=\([0-9]*\) ArrayTaskId=\([0-9]*\) .*JobState=\([A-Z_]*\).*/\1_\2 \3/p' \
        -e 't' -e 's/^JobId=\([0-9]*\) .*JobState=\([A-Z_]*\).*/\1 \2/p')
bad=$(grep -v ' COMPLETED$' <<<"$states" || true)
[[ $(wc -l <<<"$states") -eq $((shards + 1)) ]] || bad+=$'\n'"expected $((shards + 1)) jobs, scontrol shows: $states"
if [[ -n $bad ]]; then
    say "jobs that did not complete:"
    indent <<<"$bad"
    for f in "$work"/slurm/logs/*; do echo "----- $f" >&2; tail -n 20 "$f" >&2; done
    fail "the cluster sweep failed"
fi
merged=$work/slurm/merged/sweep.csv
[[ -s $merged ]] || fail "no $merged"
say "cluster sweep done: $merged"

# --- the same sweep on this machine -----------------------------------------------------------
t0=$EPOCHREALTIME
single=$work/single
say "single machine: $BOGIE sweep $scenario ${sweep_args[*]} --out $single --jobs 2 --no-plots"
"$BOGIE" sweep "$scenario" "${sweep_args[@]}" --out "$single" --jobs 2 --no-plots >"$work/log/single.out" 2>&1 ||
    { tail -n 30 "$work/log/single.out" >&2; fail "single-machine sweep failed"; }
timing+=", single-machine sweep $(seconds_since "$t0") s"
[[ -s $single/sweep.csv ]] || fail "no $single/sweep.csv"

# --- compare, without wall-time columns ---------------------------------------------------------
drop_wall_time() {  # CSV on stdout without the columns named wall_time_s or *wall_time*
    local py
    py=$(command -v /usr/bin/python3 python3 | head -n 1 || true)
    if [[ -n $py ]]; then
        "$py" - "$1" <<'PY'
import csv, sys
with open(sys.argv[1], newline="") as f:
    rows = list(csv.reader(f))
keep = [i for i, name in enumerate(rows[0]) if "wall_time" not in name.strip()]
out = csv.writer(sys.stdout, lineterminator="\n")
for row in rows:
    out.writerow([row[i] for i in keep if i < len(row)])
PY
    else
        awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) keep[i] = ($i !~ /wall_time/) }
                 { s = ""; n = 0; for (i = 1; i <= NF; i++) if (keep[i]) s = s (n++ ? FS : "") $i; print s }' "$1"
    fi
}
dropped=$(head -n 1 "$merged" | tr ',' '\n' | grep wall_time | tr '\n' ' ' || true)
say "comparing sweep.csv (dropped columns: ${dropped:-none}; $(($(wc -l <"$merged") - 1)) rows)"
drop_wall_time "$merged" >"$work/merged.csv"
drop_wall_time "$single/sweep.csv" >"$work/single.csv"
if cmp -s "$work/merged.csv" "$work/single.csv"; then
    result=PASS
    say "PASS: merged sweep.csv of $shards SLURM shards equals the single-machine sweep.csv"
    cat "$work/merged.csv" >&2
else
    diff "$work/single.csv" "$work/merged.csv" | head -n 40 >&2 || true
    if cmp -s <(sort "$work/merged.csv") <(sort "$work/single.csv"); then
        say "(the same rows in another order)"
    fi
    fail "merged sweep.csv differs from the single-machine sweep.csv (diff single merged above)"
fi
