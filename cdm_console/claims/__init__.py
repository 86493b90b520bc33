"""The claims ledger: each paper's claims as data in its robot file, checked against simulated runs.

`ledger` loads and validates the claims, `expression` parses their checks, `runs` computes the
metrics of one named run, `evaluate` runs a ledger and `cli` is `cdm-console claims`.
"""
