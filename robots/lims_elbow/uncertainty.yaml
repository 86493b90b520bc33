# Monte-Carlo uncertainty of the LIMS elbow's plant truth against the controller's nominal values
# (read by `cdm-console study mc`). Draws are about each parameter's default (robot.yaml), in its
# declared unit (`cdm-console params --robot lims_elbow`). The link's nominal-vs-true mass, CoM and
# inertia are the Appendix's fixed pair (robot.yaml) and are not drawn.
source: "paper 000 Sec. IV and Appendix: the controller assumes the nominal k and the ideal f_kin; the plant's differ"
draw:
  k_true: {distribution: uniform_about_default, fraction: 0.2, source: "Sec. IV: 'k is around 30 N/mm'; assumption: within 20 %"}
  damping_nms: {distribution: uniform_about_default, fraction: 1.0, source: "assumption: B_0 is not given; between 0 and twice the assumed value"}
  true_fkin_scale: {distribution: normal_about_default, fraction: 0.5, source: "assumption: std half of the plant's f_kin scale error (robot.yaml, plant_truth.true_fkin_scale)"}
  true_fkin_offset_mm: {distribution: normal_about_default, fraction: 0.5, source: "assumption: std half of the plant's f_kin offset (robot.yaml, plant_truth.true_fkin_offset)"}
  true_fkin_ripple_mm: {distribution: normal_about_default, fraction: 0.5, source: "assumption: std half of the plant's f_kin ripple (robot.yaml, plant_truth.true_fkin_ripple)"}
