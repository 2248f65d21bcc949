#!/usr/bin/env bash
# The figure DAG of a preset inside one Slurm allocation: make decides what is stale, every stage
# runs as a job step on CPUs of the allocation (srun --exclusive), the store names the results.
# Submit it from the project folder (README, "On a cluster"):
#
#   sbatch --ntasks=64 scripts/slurm/figures.sbatch paper            # or: make submit CORES=64
#   sbatch --ntasks=16 --cpus-per-task=4 scripts/slurm/figures.sbatch paper RESULTS=/shared/r
#
# Arguments: the preset, then any make variables (RESULTS=..., NO_BUILD=1, ...). make runs with
# -j<ntasks>; each stage gets --cpus-per-task CPUs and as many threads. make's output goes to
# <RESULTS>/<preset>/make-<job id>.log (and to the job's output file). Cancelled or out of time:
# submit it again, and make runs what is still missing; nothing half-written is ever taken for a
# result. Exit status: make's.
#SBATCH --job-name=fricjam-figures
#SBATCH --ntasks=2
#SBATCH --cpus-per-task=1
#SBATCH --mem-per-cpu=1G
#SBATCH --output=slurm-fricjam-%j.out
set -euo pipefail

if [ -z "${SLURM_JOB_ID:-}" ]; then
  echo "figures.sbatch: not inside a Slurm job; submit it: sbatch scripts/slurm/figures.sbatch PRESET" >&2
  exit 2
fi
preset=${1:?figures.sbatch: give the preset (smoke, quick, paper) as the first argument}
shift
# sbatch runs a copy of this script from its spool folder, in the folder it was submitted from
# (or --chdir): that must be the project.
if [ ! -f Makefile ] || [ ! -f scripts/slurm/figures.sbatch ]; then
  echo "figures.sbatch: $(pwd) is not the project folder; submit from there (or --chdir)" >&2
  exit 2
fi

results=results
for arg in "$@"; do
  case $arg in RESULTS=*) results=${arg#RESULTS=} ;; esac
done
tasks=${SLURM_NTASKS:-1}
cpus=${SLURM_CPUS_PER_TASK:-1}
log=$results/$preset/make-$SLURM_JOB_ID.log
mkdir -p "$results/$preset"

# The caller's make (make submit) must not hand its jobserver or flags to this one.
unset MAKEFLAGS MFLAGS MAKELEVEL MAKEOVERRIDES
echo "figures.sbatch: job $SLURM_JOB_ID on $(hostname): make -j$tasks figures PRESET=$preset," \
     "$cpus CPU(s) per stage; log $log"
make -j"$tasks" figures PRESET="$preset" STAGE_THREADS="$cpus" \
  LAUNCH="srun --exclusive --nodes=1 --ntasks=1 --cpus-per-task=$cpus" "$@" 2>&1 | tee "$log"
