#!/usr/bin/env bash
# A Slurm batch job for a dynlift study across nodes (Open MPI; one rank per node, TBB threads
# on every core of it). Submit from the repository, after building (bash scripts/setup.sh):
#
#   sbatch scripts/slurm-robustness.sh                                   # the default study below
#   sbatch scripts/slurm-robustness.sh robustness --samples 100000 --seed 7 --out out/robust
#   sbatch --nodes=8 scripts/slurm-robustness.sh sweep --x object.grasp.x=0.3:0.9:1000 --y object.mass=0.5:30:1000 --out out/sweep
#
# The arguments after the script are dynlift's. Rank 0 writes the output folder (on the shared
# file system) and stdout (this job's .out file); the other ranks write nothing. The outputs are
# byte-identical to a single-process run of the same command.
#
#SBATCH --job-name=dynlift
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=32
#SBATCH --time=02:00:00
#SBATCH --output=dynlift-%j.out
#SBATCH --error=dynlift-%j.err
set -euo pipefail

DYNLIFT="${DYNLIFT:-build/verify/dynlift}"
if [ "$#" -eq 0 ]; then
  set -- robustness --samples 10000 --seed 1 --out "out/robustness-${SLURM_JOB_ID:-local}"
fi

# One rank per node. Its TBB threads default to the cores the rank is bound to (its task's
# --cpus-per-task) shared among the node's ranks, so no --threads is needed.
if srun --mpi=list 2>&1 | grep -q pmix; then
  # Slurm starts the ranks itself (PMIx); dynlift sees PMIX_RANK and initialises MPI.
  exec srun --mpi=pmix --cpu-bind=cores "$DYNLIFT" "$@"
else
  # A Slurm without PMIx support: Open MPI's mpirun reads the allocation from Slurm.
  exec mpirun -q --map-by "ppr:1:node:PE=${SLURM_CPUS_PER_TASK:-1}" --bind-to core "$DYNLIFT" "$@"
fi
