"""What the LIMS elbow is told: the proposed hierarchical controller, the two baselines and their cable loop."""
