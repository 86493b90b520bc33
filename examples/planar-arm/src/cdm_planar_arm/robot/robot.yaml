# 2-DOF planar arm with antagonistic cable pairs: the cdm-console example robot plug-in.
# Every number of the robot lives here (SI units unless the key says otherwise); the code reads them.
title: "2-DOF planar arm, antagonistic cable pairs (example plug-in)"
urdf: planar_arm.urdf          # geometry and the plant's true inertias
joints: [shoulder, elbow]      # URDF joint names, in the order of every per-joint list below
tip_frame: tip
control_hz: 1000               # joint loop and drive command rate
plant_substeps: 4              # plant integration steps per control tick (semi-implicit Euler)

cables:                        # one antagonistic pair per joint, Hooke cables that go slack
  joint_pulley_radius_m: [0.03, 0.03]
  motor_drum_radius_m: [0.015, 0.015]
  motor_drum_position_m: [[-0.12, 0.0, 0.0], [0.08, 0.0, 0.0]]   # in the frame of the link before the joint
  pretension_n: 60.0           # tension of both cables of a pair at zero torque
  slack_warning_n: 5.0         # a cable below this is flagged
  stiffness_n_per_m: 20000.0   # nominal k of one cable (what the controller knows)

motors:
  inertia_kgm2: 1.0e-4         # drum + rotor, per motor
  viscous_nms: 1.0e-3          # per motor, N·m·s/rad

nominal:                       # what the controller knows of the links (the URDF's are the truth)
  link_masses_kg: [0.48, 0.28]

plant_truth:                   # read by the plant only
  cable_stiffness_n_per_m: 18000.0
  joint_damping_nms: 0.02

gains:                         # defaults of the controller's declared gains
  kp_nm_per_rad: [60.0, 10.0]
  kd_nms_per_rad: [3.0, 0.3]
  motor_kp_nm_per_rad: 5.0
  motor_kd_nms_per_rad: 0.03
  torque_limit_nm: [3.0, 1.5]  # below 2 r_j F0 = 3.6 N·m, so neither cable of a pair goes slack

experiments:
  reach:
    title: "Reach: a cosine move of both joints, then hold"
    duration_s: 4.0
    start_deg: [0.0, 0.0]
    target_deg: [-30.0, 45.0]
    move_time_s: 1.5
    variants: [{load_kg: 0.0}, {load_kg: 0.2}]

claims:                        # this robot's own design claims, checked as the papers' are (cdm-console claims)
  - id: reach.no_slack
    claim: "no cable of either pair goes slack on the reach, even with 0.2 kg at the tip"
    where: "design: tau_limit below 2 r_j F0 (gains.torque_limit_nm)"
    check: "reach[load_kg=0.2].pd_gravity.min_tension_n > 0"
  - id: reach.settles
    claim: "the arm ends within 0.2 deg of its target"
    where: "design: gravity compensation plus PD, README"
    value: "reach[load_kg=0].pd_gravity.final_err_deg"
    paper: 0.2
    check: "value < paper"
