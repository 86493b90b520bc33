"""How time passes for the LIMS elbow: the plant (link + cables + drive), its compiled kernel and the run."""
