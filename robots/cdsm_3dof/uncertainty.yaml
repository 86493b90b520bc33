# Monte-Carlo uncertainty of the CDSM (read by `cdm-console study mc`). Values in each parameter's
# declared unit (`cdm-console params --robot cdsm_3dof`).
source: "paper 001, Sec. 6: the attachment points are known only up to manufacturing error; its size is robot.yaml's plant_truth.routing_error"
draw:
  routing_error_seed: {distribution: seed, source: "every attachment point of the plant moves by a Gaussian error of std routing_error (robot.yaml) drawn from this seed; the controller keeps the nominal routing"}
