#!/bin/bash
# A one-node Slurm cluster in DIR, for tests: `start DIR` writes its configuration,
# starts munged, slurmctld and slurmd (Debian's packages: slurmctld slurmd
# slurm-client munge) and waits for the node; `stop DIR` stops what start started.
# Settings that work without systemd or cgroups: proctrack/linuxproc, task/none.
set -euo pipefail
cmd=$1
dir=$(realpath -m "$2")
case "$cmd" in
start)
    mkdir -p "$dir/state" "$dir/spool"
    host=$(hostname -s)
    cat > "$dir/slurm.conf" <<CONF
ClusterName=ebt
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
    printf 'CgroupPlugin=autodetect\nIgnoreSystemd=yes\n' > "$dir/cgroup.conf"
    # munged only if none answers (a running one is left alone, and not stopped).
    if ! munge -n 2> /dev/null | unmunge > /dev/null 2>&1; then
        mkdir -p /etc/munge /run/munge /var/log/munge /var/lib/munge
        [ -s /etc/munge/munge.key ] || dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 2> /dev/null
        chown -R munge:munge /etc/munge /run/munge /var/log/munge /var/lib/munge
        chmod 400 /etc/munge/munge.key
        munged --force
        touch "$dir/started-munged"
    fi
    slurmctld -f "$dir/slurm.conf"
    slurmd -f "$dir/slurm.conf"
    deadline=$((SECONDS + 60))
    while [ $SECONDS -lt $deadline ]; do
        if SLURM_CONF="$dir/slurm.conf" timeout 5 sinfo -h -o %t 2> /dev/null | grep -q idle; then
            exit 0
        fi
        sleep 1
    done
    echo "the one-node Slurm cluster did not come up; its logs:" >&2
    tail -n 40 "$dir"/slurmctld.log "$dir"/slurmd.log >&2 || true
    exit 1
    ;;
stop)
    pids=()
    for f in "$dir/slurmd.pid" "$dir/slurmctld.pid"; do
        if [ -f "$f" ]; then
            pids+=("$(cat "$f")")
        fi
    done
    if [ ${#pids[@]} -gt 0 ]; then
        kill "${pids[@]}" 2> /dev/null || true
        # Bounded: the daemons get 10 s to go, then are killed.
        for _ in $(seq 1 20); do
            kill -0 "${pids[@]}" 2> /dev/null || break
            sleep 0.5
        done
        kill -9 "${pids[@]}" 2> /dev/null || true
    fi
    if [ -f "$dir/started-munged" ]; then
        pkill -x munged || true
        rm -f "$dir/started-munged"
    fi
    ;;
*)
    echo "usage: $0 start|stop DIR" >&2
    exit 2
    ;;
esac
