# Snakemake profile for a Slurm cluster (Snakemake >= 7.19's built-in Slurm executor):
#   snakemake -s workflow/Snakefile --profile workflow/profiles/slurm \
#       --config manifest=data_samples/study.yaml out=/scratch/$USER/study lidar_slam=build/lidar_slam
# Every job is one lidar_slam process on one core. Memory and time per job are from the
# local run of data_samples/study.yaml in docs/SCALING.md, with headroom.
slurm: true
jobs: 100                 # jobs queued at once
latency-wait: 60          # seconds to wait for a node's files to show on the shared disk
rerun-incomplete: true
printshellcmds: true
default-resources:
  - mem_mb=1000
  - runtime=30            # minutes
set-threads:
  - simulate=1
  - cell=1
  - aggregate=1
set-resources:
  - simulate:mem_mb=500
  - simulate:runtime=30
  - cell:mem_mb=1000
  - cell:runtime=30
  - aggregate:mem_mb=1000
  - aggregate:runtime=15
