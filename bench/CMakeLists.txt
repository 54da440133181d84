# Google Benchmark programs (per-step cost); filled by the performance work.
