# Snakemake profile for a Slurm cluster (Snakemake >= 7.19's built-in Slurm executor):
#   snakemake -s workflow/Snakefile --profile workflow/profiles/slurm \
#       --config manifest=data_samples/study.yaml out=/scratch/$USER/study lidar_slam=build/lidar_slam
# Every job is one lidar_slam process on one core. Memory and time per job: the peaks of the
# local run of data_samples/study.yaml in docs/SCALING.md (cell 61 MB and 55 s, simulation
# 35 MB and 31 s, aggregate 33 MB and 1.2 s) with headroom for longer drives.
slurm: true
jobs: 100                 # jobs queued at once
latency-wait: 60          # seconds to wait for a node's files to show on the shared disk
rerun-incomplete: true
printshellcmds: true
default-resources:
  - mem_mb=250
  - runtime=30            # minutes
set-threads:
  - simulate=1
  - cell=1
  - aggregate=1
set-resources:
  - simulate:mem_mb=250
  - simulate:runtime=30
  - cell:mem_mb=250
  - cell:runtime=30
  - aggregate:mem_mb=250
  - aggregate:runtime=15
