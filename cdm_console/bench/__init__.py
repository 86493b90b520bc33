"""Benchmarks: `cdm-console bench` and the independent LIMS reference it measures against."""
