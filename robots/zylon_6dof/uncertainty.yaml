# Monte-Carlo uncertainty of the Zylon arm (read by `cdm-console study mc`). Values in each
# parameter's declared unit (`cdm-console params --robot zylon_6dof`).
source: "Table 1 of paper 003: the four-element cable model's k1, c2, k3, c3 with their uncertainties (robot.yaml, cable)"
set:
  cable_draw: true
draw:
  cable_seed: {distribution: seed, source: "the plant draws every cable's k1, c2, k3, c3 within Table 1's uncertainty (robot.yaml) from this seed; the controller keeps the nominal values"}
