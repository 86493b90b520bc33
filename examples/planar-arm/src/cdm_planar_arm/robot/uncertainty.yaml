# Monte-Carlo uncertainty of the planar arm's plant truth against the controller's nominal values
# (read by `cdm-console study mc --robot planar_arm`). Draws are about each parameter's default
# (robot.yaml), in its declared unit (`cdm-console params --robot planar_arm`).
source: "example design: the controller assumes robot.yaml's nominal cable stiffness and link masses"
draw:
  k_true: {distribution: uniform_about_default, fraction: 0.2, source: "assumption: a cable's stiffness within 20 % of its datasheet"}
  joint_damping: {distribution: uniform_about_default, fraction: 1.0, source: "assumption: joint friction between 0 and twice the assumed value"}
  load_kg: {distribution: uniform, low: 0.0, high: 0.2, source: "the reach experiment's loads (robot.yaml variants)"}
