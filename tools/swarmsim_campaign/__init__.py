"""swarmsim campaign runner: spec parsing, local and Slurm backends, status, resume."""
