"""The pieces of verification/report.py: running the checks and writing docs/verification.md's tables."""
