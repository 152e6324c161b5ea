# Snakemake profile for a SLURM cluster, using Snakemake's own SLURM executor (7.19+):
#   snakemake --profile workflow/profiles/slurm --config profile=paper
# One job per ensemble member; edit the account and partition for your site (or pass
# --default-resources slurm_account=... slurm_partition=...).
slurm: true
jobs: 150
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
set-threads:
  - build_engine=4
