# Snakemake profile for a SLURM cluster, using Snakemake's own SLURM executor (7.19+):
#   snakemake --profile workflow/profiles/slurm --config profile=paper
# One batch job per ensemble member and per continuum run; the build, claims, summary, manifest and
# manuscript run on the submitting machine (localrules), on at most `cores` of its cores.
# For your site: the account and partition below (or --default-resources slurm_account=...
# slurm_partition=...). The executor checks the account with `sacctmgr` (SLURM accounting, the usual
# case). On a cluster without accounting (sacctmgr answers "Only 'accounting_storage/slurmdbd' is
# supported"), delete the slurm_account line: jobs are then submitted without -A, and their state is
# read with scontrol. scripts/test-cluster runs this profile on a one-node SLURM with accounting.
slurm: true
cores: 2
jobs: 150
# (sacct once per second per running job; the executor's default, 0.03, waits half a minute per round)
max-status-checks-per-second: 1
latency-wait: 60
rerun-incomplete: true
keep-going: true
printshellcmds: true
default-resources:
  - slurm_account=granular
  - slurm_partition=compute
  - runtime=60
  - mem_mb=2000
set-resources:
  - build_engine:runtime=20
