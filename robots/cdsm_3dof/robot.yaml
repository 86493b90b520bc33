# 3-DOF six-cable serial manipulator (CDSM) for EV charging — Lou, Lin, Quan, Wei, Di, paper 001
# Every number: {value, unit, source}; sources starting with
# "assumption:" are our choices where the paper gives nothing, with the reason.
# The URDF next to this file is generated from it (python -m cdm_console.model.cdsm.urdf);
# a test fails if the two drift apart. SI internally; mm and deg only at this edge.
name: cdsm_3dof
title: 3-DOF six-cable serial manipulator (paper 001)
urdf: cdsm_3dof.urdf

# Three parallel revolute axes (Sec. 6.1), the paper's y: the arm moves in the world's x-z plane,
# gravity -z. Paper (x, y, z) in the distal frame O_k maps to (b across the link, out of plane,
# a along the link); planar model coordinates (x, y) are the world's (x, z).
arm:
  length_1: {value: 550, unit: mm, source: "assumption: not in the paper; reach ~1.25 m for the 1.012 m arc (Sec. 6.2.1)"}
  length_2: {value: 500, unit: mm, source: "assumption: as length_1"}
  length_3: {value: 200, unit: mm, source: "assumption: joint 3 to the charging-plug tip"}
  elbow_sign: {value: 1, unit: "-", source: "assumption: inverse-kinematics branch with q2 > 0 (arm hangs from its column)"}

links:
  link1:
    mass: {value: 5.0581, unit: kg, source: "Table 2: m_1"}
    inertia_yy: {value: 0.067485, unit: "kg·m²", source: "Table 2: I^1_{1,yy}, about the CoM"}
    com_x: {value: 0.069546, unit: m, source: "Table 2: r^1_{1,C1}, x (across the link)"}
    com_y: {value: 0.0, unit: m, source: "Table 2: r^1_{1,C1}, y (out of plane)"}
    com_z: {value: -0.15156, unit: m, source: "Table 2: r^1_{1,C1}, z (along the link, from O_1)"}
  link2:
    mass: {value: 4.7451, unit: kg, source: "Table 2: m_2"}
    inertia_yy: {value: 0.074783, unit: "kg·m²", source: "Table 2: I^2_{2,yy}"}
    com_x: {value: -0.073136, unit: m, source: "Table 2: r^2_{2,C2}, x"}
    com_y: {value: 0.0010443, unit: m, source: "Table 2: r^2_{2,C2}, y"}
    com_z: {value: -0.15226, unit: m, source: "Table 2: r^2_{2,C2}, z"}
  link3:
    mass: {value: 3.4377, unit: kg, source: "Table 2: m_3 (link 3 with the charging plug)"}
    inertia_yy: {value: 0.025347, unit: "kg·m²", source: "Table 2: I^3_{3,yy}"}
    com_x: {value: 0.055926, unit: m, source: "Table 2: r^3_{3,C3}, x"}
    com_y: {value: -0.0044049, unit: m, source: "Table 2: r^3_{3,C3}, y"}
    com_z: {value: -0.037974, unit: m, source: "Table 2: r^3_{3,C3}, z"}
off_axis_inertia_ratio: {value: 0.2, unit: "-", source: "assumption: I_xx = 0.2 I_yy, I_zz(out of plane) = I_yy; planar motion never uses them"}

# Six cables, six attachment points each (36 points, 30 segments, Sec. 6.1). Two antagonistic
# cables end on each link. A cable crossing joint k passes an eyelet on the proximal body at
# R(neutral_k) (-eyelet_depth, +-w) from the joint and one on the distal body at (eyelet_depth, +-w),
# so the moment arm is w at the joint's neutral angle and stays positive within +-2 atan(w/d).
routing:
  neutral_1: {value: -142, unit: deg, source: "assumption: mid-range of q1 along the charging path"}
  neutral_2: {value: 99, unit: deg, source: "assumption: mid-range of q2 along the path"}
  neutral_3: {value: 46, unit: deg, source: "assumption: mid-range of q3 along the path"}
  eyelet_depth: {value: 30, unit: mm, source: "assumption: eyelet distance from the joint axis along the link"}
  guide_pitch: {value: 50, unit: mm, source: "assumption: spacing of the guide pulleys that carry a cable along a body"}
  arm_link1_j1: {value: 120, unit: mm, source: "assumption: moment arm at joint 1 of the cables ending on link 1"}
  arm_link2_j1: {value: 110, unit: mm, source: "assumption: cables ending on link 2, at joint 1"}
  arm_link2_j2: {value: 90, unit: mm, source: "assumption: cables ending on link 2, at joint 2"}
  arm_link3_j1: {value: 100, unit: mm, source: "assumption: cables ending on link 3, at joint 1"}
  arm_link3_j2: {value: 80, unit: mm, source: "assumption: cables ending on link 3, at joint 2"}
  arm_link3_j3: {value: 50, unit: mm, source: "assumption: cables ending on link 3, at joint 3"}
  capstan_mu: {value: 0.2, unit: "-", source: "Appendix A: mu = 0.2 (e^{mu phi} per attachment point, eq. A2, A4)"}
  capstan_v_sat: {value: 10, unit: mm/s, source: "assumption: sliding speed where the capstan direction saturates (tanh); see routing.py"}

# Ball-screw drives, eqs. (8)-(9).
actuators:
  lead_per_rad: {value: 0.6366e-3, unit: m/rad, source: "Table 2: D (a 4 mm lead)"}
  motor_inertia: {value: 9.6e-6, unit: "kg·m²", source: "Table 2: J_m"}
  screw_inertia: {value: 6.8e-6, unit: "kg·m²", source: "Table 2: J_s"}
  slider_mass: {value: 0.386, unit: kg, source: "Table 2: M_T"}
  slider_damping: {value: 50, unit: N·s/m, source: "assumption: C_T is not given; light viscous loss of screw and guide"}

cables:
  stiffness: {value: 100, unit: N/mm, source: "assumption: steel rope plus load cell, lumped at the input side"}
  damping: {value: 2000, unit: N·s/m, source: "assumption: rope and load-cell damping; damping ratio ~0.5 of the 41 kg reflected slider on 100 N/mm, which the RISE law (58)-(59), a double integral of the tension error, needs"}

joints:
  viscous_friction: {value: 0.5, unit: "N·m·s/rad", source: "assumption: F = F_ii I_3, one coefficient (A5: pi_13 = F_ii)"}

sensors:
  joint_encoder_bits: {value: 24, unit: bit, source: "assumption: 'accurate' joint encoders (Sec. 6.1), 24-bit absolute as on the LIMS rig"}
  motor_encoder_bits: {value: 17, unit: bit, source: "assumption: servo-motor encoder"}
  tension_resolution: {value: 0.1, unit: N, source: "assumption: S-type load cells through a weight transmitter (Sec. 6.1)"}

rates:
  control_period: {value: 4, unit: ms, source: "Sec. 6.1: 4 ms control cycle (load cells and joint encoders)"}
  plant_step: {value: 1, unit: ms, source: "assumption: a simulation choice; halving it changes the mean path error by < 3 % (tested)"}

tensions:
  t_min: {value: 100, unit: N, source: "assumption: lower bound of the distribution; 20 N let the start transient slacken cables (tracking error of the ball-screw loop)"}
  t_max: {value: 1500, unit: N, source: "assumption: upper bound (ball-screw force at 1 N·m motor torque)"}
  alarm_margin: {value: 75, unit: N, source: "assumption: safe envelope; the tension loop keeps every cable within 51 N of [t_min, t_max] in the three default runs, so a cable more than 75 N outside raises an alarm"}
  runaway_factor: {value: 2, unit: "-", source: "assumption: a cable above twice T_max has run away (beyond what the ball screw can hold); the run stops as diverged"}

# The plant's attachment points differ from the nominal ones by a seeded random offset: the
# kinematic uncertainty eta of eq. (31) that the robust terms must absorb.
plant_truth:
  routing_error: {value: 1.0, unit: mm, source: "assumption: std of attachment-point errors (the paper's uncertain attachment coordinates)"}
  routing_error_seed: {value: 1, unit: "-", source: "assumption: seed of that error"}

path:
  radius: {value: 1.012, unit: m, source: "Sec. 6.2.1: R"}
  central_angle: {value: 0.5393, unit: rad, source: "Sec. 6.2.1: psi"}
  phi0: {value: -0.6109, unit: rad, source: "Sec. 6.2.1: phi_0"}
  phi1: {value: 0.5271, unit: rad, source: "Sec. 6.2.1: phi_1"}
  # The arc turns counter-clockwise (tangent -0.012 rad at P0, phi1 at P1) and hangs below the base:
  # joint ranges along it stay within 50 deg (q1), 9 deg (q2), 20 deg (q3).
  centre_x: {value: -200, unit: mm, source: "assumption: arc centre relative to joint 1 (Figure 6 missing)"}
  centre_y: {value: 300, unit: mm, source: "assumption: as centre_x; planar y is the world's z"}
  arc_duration: {value: 5, unit: s, source: "Sec. 6.2.3: the line starts at about t = 5 s"}
  line_length: {value: 100, unit: mm, source: "assumption: pre-plugging to plugging distance"}
  line_duration: {value: 3, unit: s, source: "assumption: the line segment lasts 3 s (the paper gives no duration)"}
  initial_error: {value: 0.15, unit: rad, source: "Sec. 6.2.2: q(0) = q_d(0) + 0.15 on each joint"}

# Controller presets: names and units of the declared parameters (cdm_console/control/cdsm/).
controllers:
  theorem1:
    # eps1 deviates from Table 3 (0.04): at the 4 ms tick the boundary-layer gain rho/eps1 = 3250 N·m·s/rad
    # is far beyond what the sampled loop tolerates; the demand then chatters between the tension
    # bounds and cables go slack. The chatter stops between 0.4 and 0.5 rad/s; 0.8 keeps a margin
    # (results then change < 1 % when the plant step is halved). `--set eps1=0.04` runs Table 3 exactly.
    source: "Table 3 (high level: Theorem 1 with the boundary layer (52); low level: Theorem 3); eps1 widened, see above"
    values: {Lambda: 5, KD_1: 5, KD_2: 10, KD_3: 5, rho: 130, eps1: 0.8,
             Kpi_1: 2.0e3, Kpi_2: 1.0e5, Kpi_3: 5.0e4, Kpi_4: 5.0e5, Kpi_5: 5.0e5, Kpi_6: 5.0e5, Kpi_7: 5.0e5,
             Kpi_8: 9.0e5, Kpi_9: 9.0e4, Kpi_10: 9.0e6, Kpi_11: 5.0e6, Kpi_12: 9.0e6, Kpi_13: 3.0e4,
             pi_hat0_scale: 0.9, Lambda1: 1, K_s: 3, K_r: 2}
  theorem2:
    # Table 4 exactly. Its eps2 = 0.04 N·m·rad/s makes (20)'s layer |sigma| < eps2/vs only 2.7 mrad/s
    # (gain vs^2/eps2 = 5600 N·m·s/rad): the robust term switches at the 4 ms tick and the desired
    # tensions chatter by ~100 N, but the distribution never hits its bounds and no cable slackens.
    # Unlike Table 3's eps1 we keep it: the chatter-free layer of Theorem 1's preset (gain 162,
    # eps2 = 1.385) leaves Theorem 2 only K_D Lambda = 4 N·m/rad of stiffness and worse tracking (tested).
    # pi_proj_range (the Proj box of (21)) is not given in the paper: an assumption, pi_hat within pi (1 +- 1).
    source: "Table 4 (high level: Theorem 2; low level as Table 3); pi_proj_range assumed, see above"
    values: {Lambda: 0.8, KD_1: 5, KD_2: 5, KD_3: 5, lambda_s: 0.5, beta0: 0.01, beta: 0.01, eps2: 0.04,
             varsigma0: 15,
             Kpi_1: 2.0e1, Kpi_2: 1.0e5, Kpi_3: 0.5e4, Kpi_4: 5.0e2, Kpi_5: 5.0e1, Kpi_6: 1.0e5, Kpi_7: 1.0e4,
             Kpi_8: 5.0e4, Kpi_9: 3.0e2, Kpi_10: 1.0e5, Kpi_11: 1.0e5, Kpi_12: 5.0e5, Kpi_13: 2.0e2,
             pi_hat0_scale: 0.9, pi_proj_range: 1.0, Lambda1: 1, K_s: 3, K_r: 2}
  pid:
    # Not tuned on the charging metric: independent-joint pole placement (control/cdsm/pid_tuning.py),
    # three poles at -5 rad/s (Table 3's Lambda) on each joint's effective inertia at q_d(0), the
    # nominal M_ii plus the ball screws reflected through the cables: (7.664, 3.178, 0.330) kg·m².
    # Kp = 3 J w^2, Ki = J w^3, Kd = 3 J w - F. A test recomputes these values from the rule.
    # The PID starts at t = 0 with an empty integral, as the theorems start from pi_hat(0) and vs_hat(0):
    # a model-free baseline has no g(q(0)) to preload, so the arm sags for ~0.4 s (simulation.py, tested).
    # `--set pid_start=holding` preloads the nominal g(q(0)) instead; Theorem 2 then loses (tested).
    source: "assumption: Sec. 6.2.4 says 'well-tuned PID' without gains; pole placement at Table 3's Lambda (see above)"
    values: {Kp_1: 574.77, Kp_2: 238.36, Kp_3: 24.73, Ki_1: 957.95, Ki_2: 397.27, Ki_3: 41.21,
             Kd_1: 114.45, Kd_2: 47.17, Kd_3: 4.45, Lambda1: 1, K_s: 3, K_r: 2}

# The claims ledger of Sec. 6.2 (format: cdm_console/claims/ledger.py; `cdm-console claims --robot
# cdsm_3dof`). The paper reports this experiment only in figures, so the checks are its qualitative
# statements; thresholds that read "small" or "well tracked" say their reading in the claim.
claims:
  - id: theorem1.tensions_positive
    claim: "with Theorems 1 and 3 every cable tension stays positive"
    where: "Sec. 6.2.2, Fig. 11"
    value: "charging.theorem1.min_tension_n"
    check: "value > 0"
  - id: theorem2.tensions_positive
    claim: "with Theorems 2 and 3 every cable tension stays positive"
    where: "Sec. 6.2.3, Fig. 16"
    value: "charging.theorem2.min_tension_n"
    check: "value > 0"
  - id: theorem1.tensions_tracked
    why: "The desired tensions chatter: the robust term of (18)-(19) switches at the 4 ms tick even with eps1 widened to 0.8 (see the preset's note), so the distribution's output changes by 79 N rms from one tick to the next (PID: 3.4 N). The ball-screw loop of Theorem 3 on 100 N/mm with the 41 kg reflected slider mass cannot follow a 125 Hz switching demand, so the rms error (64 N) is essentially that chatter; PID's demand is smooth and its error is 10.9 N. Table 3's eps1 = 0.04 chatters more (preset note)."
    claim: "the tensions are well tracked (Theorem 3): rms tracking error below 10 % of the mean tension"
    where: "Sec. 6.2.2, Fig. 11"
    value: "charging.theorem1.tension_track_err_rms_n"
    check: "value < 0.1 * charging.theorem1.mean_tension_n"
  - id: theorem2.tensions_tracked
    why: "As for Theorem 1, but with Table 4's eps2 = 0.04 kept exactly: the desired tensions change by 129 N rms per 4 ms tick (PID: 3.4 N), which the tension loop cannot follow; the 101 N rms error is that chatter."
    claim: "the tensions are well tracked (Theorem 3): rms tracking error below 10 % of the mean tension"
    where: "Sec. 6.2.3, Fig. 16"
    value: "charging.theorem2.tension_track_err_rms_n"
    check: "value < 0.1 * charging.theorem2.mean_tension_n"
  - id: theorem1.error_bounded
    claim: "the joint-tracking error remains within a small bounded area: it ends below a tenth of its start"
    where: "Sec. 6.2.2, Fig. 8"
    value: "charging.theorem1.joint_err_norm_final"
    check: "value < 0.1 * charging.theorem1.joint_err_norm_max_s1"
  - id: theorem2.error_bounded
    claim: "the joint-tracking error remains within a small bounded area: it ends below a tenth of its start"
    where: "Sec. 6.2.3, Fig. 13"
    value: "charging.theorem2.joint_err_norm_final"
    check: "value < 0.1 * charging.theorem2.joint_err_norm_max_s1"
  - id: theorem1.pi_not_converged
    claim: "the adaptive parameters stay bounded and do not converge: ||pi_tilde|| reaches a non-null steady value"
    where: "Sec. 6.2.2, Fig. 9"
    value: "charging.theorem1.param_err_norm_final"
    check: "0.1 * charging.theorem1.param_err_norm_initial < value and charging.theorem1.param_err_norm_max < 2 * charging.theorem1.param_err_norm_initial"
  - id: theorem2.pi_not_converged
    claim: "||pi_tilde|| stays bounded and reaches a non-null steady value (Theorem 2)"
    where: "Sec. 6.2.3, Fig. 14a"
    value: "charging.theorem2.param_err_norm_final"
    check: "0.1 * charging.theorem2.param_err_norm_initial < value and charging.theorem2.param_err_norm_max < 2 * charging.theorem2.param_err_norm_initial"
  - id: theorem2.varsigma_settles
    claim: "varsigma_hat reaches near a non-null steady value: it changes by less than 5 % in the last second"
    where: "Sec. 6.2.3, Fig. 14b"
    value: "charging.theorem2.varsigma_hat_final"
    check: "value > 0 and charging.theorem2.varsigma_hat_drift_last_s < 0.05"
  - id: theorem2.smoother_start
    why: "Table 4's Lambda = 0.8 (Theorem 2) against Table 3's Lambda = 5 (Theorem 1): the sliding variable weights the position error by Lambda, so Theorem 2 removes the 0.26 rad start error (0.15 rad per joint, Sec. 6.2.2) more slowly: mean error norm in 0-1 s 0.184 rad against 0.074 rad for Theorem 1. Neither start oscillates in the sim; the paper's 'more stable' may describe oscillation on the rig (Figures 8 and 13 are missing from the text), which the sim does not show."
    claim: "the tracking in 0-1 s is more stable with Theorem 2 than with Theorem 1 (smaller mean error)"
    where: "Sec. 6.2.3, Figs. 8, 13"
    value: "charging.theorem2.joint_err_norm_mean_s1"
    check: "value < charging.theorem1.joint_err_norm_mean_s1"
  - id: theorem2.error_grows_at_line
    why: "At 5 s the reference acceleration jumps from the arc's cubic to the line's trapezoid, but with the assumed line (100 mm in 3 s, one third accelerating, Figure 6 missing) the jump is only 0.05 m/s² at the plug, a joint-torque step of well under 1 N·m against robust terms of tens of N·m: the error rises by 0.36 mrad with Theorem 1 and by round-off only (0 to 0.14 mrad, depending on the CPU's BLAS kernels) with Theorem 2. The paper's line is not given; the claim cannot be tested without its length and timing."
    claim: "the joint error grows markedly at 5-6 s (start of the line) with Theorem 2, not with Theorem 1"
    where: "Sec. 6.2.3, Figs. 8, 13"
    value: "charging.theorem2.joint_err_rise_line_s1"
    check: "value > 2 * charging.theorem1.joint_err_rise_line_s1 and value > 0.1 * charging.theorem2.joint_err_norm_max_s1"
  - id: pid.larger_tensions
    why: "The tensions are the distribution's (17) for the same T_min = 100 N and T_max for every controller: their level is set by the internal force that keeps all six cables above T_min, and the mean |mu| differs little (PID 16.7, Theorem 1 17.7, Theorem 2 18.5 N·m), so the mean tensions agree within 3 % (244.6 / 243.3 / 249.8 N). The paper's PID drove its own tension set-points; with one shared distribution no controller can use larger tensions on average."
    claim: "the PID's cable tensions are larger than both theorems' (more energy)"
    where: "Sec. 6.2.4, Figs. 11, 16, 18"
    value: "charging.pid.mean_tension_n"
    check: "value > max(charging.theorem1.mean_tension_n, charging.theorem2.mean_tension_n)"
  - id: theorems.beat_pid
    claim: "both proposed controllers follow the path better than PID (mean path error)"
    where: "Sec. 6.2.4, Fig. 17"
    value: "charging.pid.ee_path_err_mean_mm"
    check: "max(charging.theorem1.ee_path_err_mean_mm, charging.theorem2.ee_path_err_mean_mm) < value"
