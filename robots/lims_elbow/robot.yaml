# LIMS elbow cable-driven mechanism — Liang, Gao et al., paper 000.
# Every physical number carries its unit and its source. Units are converted to SI on load.
# `plant_truth` (with `cables`) is read by the simulated plant only: the declared plant-truth
# parameters take their defaults from here; controllers see `nominal`, measurements and
# (optionally) a saved calibration.
name: lims_elbow
title: LIMS elbow (paper 000)
urdf: lims_elbow.urdf

geometry:
  d: {value: 31, unit: mm, source: "Appendix: half the distance between the pulley centres"}
  h: {value: 80, unit: mm, source: "Appendix: diameter of the rolling circular part"}
  n: {value: 4, unit: "-", source: "Appendix: straight cable segments per pulley pair"}
  rho: {value: 17, unit: mm, source: "Appendix: motor drum radius"}
  tip_distance: {value: 244, unit: mm, source: "Appendix: end surface to the rolling circle's centre; loads hang here"}

link:
  mass: {value: 1.07, unit: kg, source: "Appendix: m, total mass of the elbow link"}
  com_distance: {value: 94, unit: mm, source: "Appendix: e, CoM to the centre of the circular part"}
  inertia_com: {value: 0.01, unit: "kg·m²", source: "Appendix: J_c, about the CoM"}

cables:
  stiffness: {value: 30, unit: N/mm, source: "Sec. IV: k is around 30 N/mm"}
  pretension: {value: 24, unit: N, source: "Sec. IV: F1 = 18 N, F2 = 30 N at theta = 0 under gravity, i.e. F_p = 24 N on both"}
  slack_limit: {value: 10, unit: N, source: "Sec. IV: F_0, below which slack is not tolerated (monitored, not a force law)"}

actuator:
  drum_inertia: {value: 0.00015, unit: "kg·m²", source: "Sec. IV: J_rho (Maxon RE35 motor + 21:1 gear, at the drum)"}

sensors:
  joint_encoder_bits: {value: 24, unit: bit, source: "Sec. IV: JinGang MPT encoder, 24-bit per turn"}
  tension_resolution: {value: 0.01, unit: N, source: "Sec. IV: Simba Touch tension sensors"}
  motor_encoder_counts: {value: 42000, unit: "-", source: "assumption: 500-line quadrature (2000 counts) x 21:1 per drum turn; not given in the paper"}

rates:
  joint_loop: {value: 1000, unit: Hz, source: "Sec. IV: joint loop on the PC at about 1000 Hz"}
  drive: {value: 10000, unit: Hz, source: "Sec. IV: Elmo drive, cyclic synchronous position mode at 10 kHz"}
  plant: {value: 10000, unit: Hz, source: "assumption: a simulation choice, RK4 at the drive rate; halving it changes Exp 1 MAE by < 2 % (tested)"}

nominal:
  inertia_com: {value: 0.1, unit: "kg·m²", source: "Appendix: nominal J_c"}
  com_distance: {value: 100, unit: mm, source: "Appendix: nominal e"}
  mass: {value: 0.4, unit: kg, source: "Appendix: nominal m"}
  stiffness: {value: 30, unit: N/mm, source: "Sec. IV: k (used in the feed-forward rho*2kl of eq. 11)"}

plant_truth:
  damping: {value: 0.02, unit: "N·m·s/rad", source: "assumption: B_0 is not given; small viscous joint friction"}
  true_fkin_scale: {value: 0.002, unit: "-", source: "assumption: the real f_kin differs from the ideal one (Sec. III-C calibrates it); a 0.2 % scale error"}
  true_fkin_offset: {value: 0.05, unit: mm, source: "assumption: constant cable-length offset of the real f_kin"}
  true_fkin_ripple: {value: 0.02, unit: mm, source: "assumption: amplitude of a 3-theta ripple in the real f_kin's cable length"}
  motor_offset: {value: 0.37, unit: rad, source: "assumption: raw motor encoder reading at the true zero (unknown to controllers)"}

# Controller presets: names and units are those of the declared parameters
# (`cdm-console params --robot lims_elbow --controller NAME`); validated on load.
controllers:
  proposed:
    source: "Sec. IV: A, B, alpha, kbar, P, K1, K2, differentiator L and lambda, 25 ms filter"
    values: {A: 766.6, B: 9.43, alpha: 100, kbar: 46, P1: 0.94, P2: 2.35, P3: 47.18, K1: 213.3, K2: 1.06,
             L: 50000, lambda0: 1.1, lambda1: 3.06, lambda2: 4.16, lambda3: 3.0, qd_filter_ms: 25}
  pid:
    source: "Sec. IV: Kp, Kd, Ki; K1, K2, differentiator and filter as the proposed controller"
    values: {Kp: 943.59, Kd: 11.79, Ki: 1179.50, kbar: 46, K1: 213.3, K2: 1.06,
             L: 50000, lambda0: 1.1, lambda1: 3.06, lambda2: 4.16, lambda3: 3.0, qd_filter_ms: 25}
  kinematics:
    source: "Sec. IV, eq. 23: K1, K2, differentiator and filter as the proposed controller"
    values: {K1: 213.3, K2: 1.06, L: 50000, lambda0: 1.1, lambda1: 3.06, lambda2: 4.16, lambda3: 3.0, qd_filter_ms: 25}

# Experiments 1-5 of Sec. IV as data. `set` holds parameter values, `variants` the runs the
# paper reports, `controllers` those it compares (default: all), `paper` its numbers
# (metric name -> controller -> one value per variant).
experiments:
  exp1:
    title: "Exp 1: cosine ramp with loads 0 / 0.7 / 1.5 kg"
    source: "Sec. IV Experiment 1, Table I: theta_d = pi/12 + pi/8 (1 - cos(pi t / 18))"
    duration_s: 18
    set: {trajectory: cosine_ramp, offset_deg: 15, amplitude_deg: 22.5, ramp_time_s: 18, tau_m: 13.8}
    variants: [{load_kg: 0.0}, {load_kg: 0.7}, {load_kg: 1.5}]
    paper:
      mae_deg: {proposed: [0.010, 0.012, 0.015], pid: [0.033, 0.038, 0.047], kinematics: [0.094, 0.120, 0.238]}
  exp2:
    title: "Exp 2: fast sine, 0.7 kg"
    source: "Sec. IV Experiment 2, Tables II-III: theta_d = pi/36 - pi/36 sin(omega t)"
    duration_s: 6
    mae_window_s: [1.8, 6.0]
    set: {trajectory: sine, offset_deg: 5, amplitude_deg: -5, load_kg: 0.7, tau_m: 13.8}
    variants: [{omega: 6.283185307179586}, {omega: 9.42477796076938}, {omega: 12.566370614359172}]
    paper:
      mae_deg: {proposed: [0.055, 0.110, 0.270], pid: [0.185, 0.221, 0.234], kinematics: [0.168, 0.230, 0.300]}
      mae_deg_window: {proposed: [null, null, 0.112], pid: [null, null, 0.194], kinematics: [null, null, 0.273]}
      tau_hat_min_nm: &table3_min {proposed: [-3.42, -3.49, -3.57], pid: [-3.40, -3.93, -4.65], kinematics: [-3.44, -3.99, -4.58]}
      tau_hat_max_nm: &table3_max {proposed: [-2.47, -2.08, -0.18], pid: [-2.52, -2.09, -0.93], kinematics: [-2.31, -1.84, -0.75]}
      # Table III read over 1.8-6 s (mae_window_s), beside the whole run: the window in which the paper
      # calls the motion approximately periodic (Table II's last column). Figs. 5-6 span the whole 0-6 s,
      # whose start from rest (theta_d'(0) != 0) the sim's whole-run range includes:
      tau_hat_min_nm_window: *table3_min
      tau_hat_max_nm_window: *table3_max
  exp3:
    title: "Exp 3: 2-degree steps, 0.7 kg"
    source: "Sec. IV Experiment 3; assumption: instant 2-deg steps, 1 s apart, three up then three down (timing and shape not given; instant because the paper has sigma saturate at each step, which the sim's steps do only with a rise of 0.05 s or less: see exp3.min_tension.proposed)"
    duration_s: 7
    controllers: [proposed, pid]
    set: {trajectory: steps, offset_deg: 0, step_deg: 2, step_period_s: 1.0, n_steps: 3, load_kg: 0.7, tau_m: 13.8}
    variants: [{}]
    paper:
      min_tension_n: {proposed: [11.08], pid: [9.08]}
  exp4:
    title: "Exp 4: compliant motion, theta_d = 0, dragged both ways"
    source: "Sec. IV Experiment 4 (the drag is a virtual hand: spring-damper at the tip, +-20 deg)"
    duration_s: 12
    controllers: [proposed]
    set: {trajectory: hold, offset_deg: 0, drag_amplitude_deg: 20, drag_period_s: 10}
    variants: [{tau_m: 3.0}, {tau_m: 5.0}, {tau_m: 7.0}]
    paper: {}
  exp5:
    title: "Exp 5: stopped by a wooden stick"
    source: "Sec. IV Experiment 5: theta_d = 23 pi/180 - pi/18 (1 - cos(2 pi t / 9)), tau_m = 5.7 N m, the stick's strength 1.2-3 N (its upper end here); assumption: no load (none given; 0.3 kg would already need -2.07 N·m of static torque at the stick, against the held -2.1 N·m), the stick met at theta_d(2 s) = 14.74 deg (contact from t = 2 s) at the tip (the largest lever, the least force: see exp5.stick_held)"
    duration_s: 18
    controllers: [proposed, pid]
    set: {trajectory: cosine_ramp, offset_deg: 23, amplitude_deg: -10, ramp_time_s: 4.5, tau_m: 5.7,
          stick_enabled: true, stick_angle_deg: 14.74, stick_break_n: 3.0}
    variants: [{}]
    paper: {}

# The claims ledger: every claim of Sec. IV as data (format: cdm_console/claims/ledger.py).
# `check` relates metrics of named runs, EXPERIMENT[PARAM=VALUE].CONTROLLER.METRIC; `value` and
# `paper` are the sim's and the paper's number shown side by side. A claim that fails carries
# `why`, the physical reason found by investigation; no parameter is tuned to make a claim hold.
# Table cells are read as "the controller achieves this or better" (check value <= paper): the
# simulated rig, with its non-idealities off, should do no worse than the real one. A claim with a
# `value` and no `paper` takes the paper's number from its experiment's `paper` table above.
claims:
  - id: exp1.order.0kg
    claim: "MAE: proposed < PID < kinematics, no load"
    where: "Sec. IV Exp 1, Table I"
    check: "exp1[load_kg=0].proposed.mae_deg < exp1[load_kg=0].pid.mae_deg < exp1[load_kg=0].kinematics.mae_deg"
  - id: exp1.order.0.7kg
    claim: "MAE: proposed < PID < kinematics, 0.7 kg"
    where: "Sec. IV Exp 1, Table I"
    check: "exp1[load_kg=0.7].proposed.mae_deg < exp1[load_kg=0.7].pid.mae_deg < exp1[load_kg=0.7].kinematics.mae_deg"
  - id: exp1.order.1.5kg
    claim: "MAE: proposed < PID < kinematics, 1.5 kg"
    where: "Sec. IV Exp 1, Table I"
    check: "exp1[load_kg=1.5].proposed.mae_deg < exp1[load_kg=1.5].pid.mae_deg < exp1[load_kg=1.5].kinematics.mae_deg"
  - id: exp1.no_saturation
    claim: "sigma(tau_R) never saturates at tau_m = 13.8 N·m"
    where: "Sec. IV Exp 1"
    check: "exp1[load_kg=0].proposed.sigma_saturated_s + exp1[load_kg=0.7].proposed.sigma_saturated_s + exp1[load_kg=1.5].proposed.sigma_saturated_s == 0"
  - {id: table1.proposed.0kg, claim: "Table I: proposed MAE, no load", where: "Table I", value: "exp1[load_kg=0].proposed.mae_deg", check: "value <= paper"}
  - {id: table1.proposed.0.7kg, claim: "Table I: proposed MAE, 0.7 kg", where: "Table I", value: "exp1[load_kg=0.7].proposed.mae_deg", check: "value <= paper"}
  - {id: table1.proposed.1.5kg, claim: "Table I: proposed MAE, 1.5 kg", where: "Table I", value: "exp1[load_kg=1.5].proposed.mae_deg", check: "value <= paper"}
  - {id: table1.pid.0kg, claim: "Table I: PID MAE, no load", where: "Table I", value: "exp1[load_kg=0].pid.mae_deg", check: "value <= paper"}
  - {id: table1.pid.0.7kg, claim: "Table I: PID MAE, 0.7 kg", where: "Table I", value: "exp1[load_kg=0.7].pid.mae_deg", check: "value <= paper"}
  - {id: table1.pid.1.5kg, claim: "Table I: PID MAE, 1.5 kg", where: "Table I", value: "exp1[load_kg=1.5].pid.mae_deg", check: "value <= paper"}
  - {id: table1.kinematics.0kg, claim: "Table I: kinematics MAE, no load", where: "Table I", value: "exp1[load_kg=0].kinematics.mae_deg", check: "value <= paper"}
  - {id: table1.kinematics.0.7kg, claim: "Table I: kinematics MAE, 0.7 kg", where: "Table I", value: "exp1[load_kg=0.7].kinematics.mae_deg", check: "value <= paper"}
  - {id: table1.kinematics.1.5kg, claim: "Table I: kinematics MAE, 1.5 kg", where: "Table I", value: "exp1[load_kg=1.5].kinematics.mae_deg", check: "value <= paper"}
  - id: exp2.order.2pi
    claim: "MAE: proposed lowest at omega = 2 pi/s"
    where: "Sec. IV Exp 2, Table II"
    check: "exp2[omega=6.283185307179586].proposed.mae_deg < min(exp2[omega=6.283185307179586].pid.mae_deg, exp2[omega=6.283185307179586].kinematics.mae_deg)"
  - id: exp2.order.3pi
    claim: "MAE: proposed lowest at omega = 3 pi/s"
    where: "Sec. IV Exp 2, Table II"
    check: "exp2[omega=9.42477796076938].proposed.mae_deg < min(exp2[omega=9.42477796076938].pid.mae_deg, exp2[omega=9.42477796076938].kinematics.mae_deg)"
  - id: exp2.4pi.pid_slightly_better
    why: "The paper's trade-off needs sigma to stay saturated at -tau_m 'several times' in 0-1.8 s. In the sim tau_R exceeds 13.8 N·m once, for 19 ms (max |tau_R| 15.4 N·m, max |theta_tilde| 0.89 deg at the start from rest with theta_d'(0) = -1.1 rad/s), which costs little: proposed 0.058 deg against PID 0.164 deg over the run. The rig's larger errors (its MAE is 5 x the sim's) keep tau_R beyond 13.8 N·m for longer; the sim's ideal sensors and drive do not."
    claim: "at omega = 4 pi/s the proposed MAE is slightly higher than PID's (sigma saturates in 0-1.8 s)"
    where: "Sec. IV Exp 2, Table II, Figs. 5c, 6c"
    check: "exp2[omega=12.566370614359172].proposed.mae_deg > exp2[omega=12.566370614359172].pid.mae_deg"
  - id: exp2.4pi.window_order
    claim: "from 1.8 s to 6 s at omega = 4 pi/s the proposed MAE is lower than PID's"
    where: "Sec. IV Exp 2, Table II (last column)"
    check: "exp2[omega=12.566370614359172].proposed.mae_deg_window < exp2[omega=12.566370614359172].pid.mae_deg_window"
  - {id: table2.proposed.2pi, claim: "Table II: proposed MAE, 2 pi/s", where: "Table II", value: "exp2[omega=6.283185307179586].proposed.mae_deg", check: "value <= paper"}
  - {id: table2.proposed.3pi, claim: "Table II: proposed MAE, 3 pi/s", where: "Table II", value: "exp2[omega=9.42477796076938].proposed.mae_deg", check: "value <= paper"}
  - {id: table2.proposed.4pi, claim: "Table II: proposed MAE, 4 pi/s", where: "Table II", value: "exp2[omega=12.566370614359172].proposed.mae_deg", check: "value <= paper"}
  - {id: table2.proposed.4pi.window, claim: "Table II: proposed MAE, 4 pi/s, 1.8-6 s", where: "Table II", value: "exp2[omega=12.566370614359172].proposed.mae_deg_window", check: "value <= paper"}
  - {id: table2.pid.2pi, claim: "Table II: PID MAE, 2 pi/s", where: "Table II", value: "exp2[omega=6.283185307179586].pid.mae_deg", check: "value <= paper"}
  - {id: table2.pid.3pi, claim: "Table II: PID MAE, 3 pi/s", where: "Table II", value: "exp2[omega=9.42477796076938].pid.mae_deg", check: "value <= paper"}
  - {id: table2.pid.4pi, claim: "Table II: PID MAE, 4 pi/s", where: "Table II", value: "exp2[omega=12.566370614359172].pid.mae_deg", check: "value <= paper"}
  - {id: table2.pid.4pi.window, claim: "Table II: PID MAE, 4 pi/s, 1.8-6 s", where: "Table II", value: "exp2[omega=12.566370614359172].pid.mae_deg_window", check: "value <= paper"}
  - {id: table2.kinematics.2pi, claim: "Table II: kinematics MAE, 2 pi/s", where: "Table II", value: "exp2[omega=6.283185307179586].kinematics.mae_deg", check: "value <= paper",
     why: "The kinematics controller has no joint feedback: its error is the cable stretch under the load torque (about tau/(2 k (dl/dtheta)^2)) plus the f_kin error. With k = 30 N/mm exactly (the paper: 'around 30') the sim's error at 2 pi/s is 7 % above the rig's (0.180 against 0.168 deg) while it is below at 3 pi and 4 pi/s; a few per cent stiffer true cables would match, within the paper's 'around'. Not tuned."}
  - {id: table2.kinematics.3pi, claim: "Table II: kinematics MAE, 3 pi/s", where: "Table II", value: "exp2[omega=9.42477796076938].kinematics.mae_deg", check: "value <= paper"}
  - {id: table2.kinematics.4pi, claim: "Table II: kinematics MAE, 4 pi/s", where: "Table II", value: "exp2[omega=12.566370614359172].kinematics.mae_deg", check: "value <= paper"}
  - {id: table2.kinematics.4pi.window, claim: "Table II: kinematics MAE, 4 pi/s, 1.8-6 s", where: "Table II", value: "exp2[omega=12.566370614359172].kinematics.mae_deg_window", check: "value <= paper"}
  - id: exp2.tau_floor.whole_run
    why: "The whole run starts from rest while theta_d'(0) = -(pi/36) omega != 0, so every controller first accelerates the link hard: tau_hat reaches -5.5 / -6.5 / -6.9 N·m in the first 0.2 s. Table III's ranges match the steady motion the figures show; over the window 1.8-6 s see exp2.tau_floor.window."
    claim: "tau_hat of the proposed controller never below -3.57 N·m in all three tests (whole run)"
    where: "Sec. IV Exp 2, Table III"
    value: "exp2[omega=12.566370614359172].proposed.tau_hat_min_nm"
    check: "min(exp2[omega=6.283185307179586].proposed.tau_hat_min_nm, exp2[omega=9.42477796076938].proposed.tau_hat_min_nm, value) >= paper"
  - id: exp2.tau_floor.window
    why: "Over the steady window 1.8-6 s the sim's ranges are [-3.41, -2.87] / [-3.75, -2.53] / [-4.23, -2.04] N·m (paper [-3.42, -2.47] / [-3.49, -2.08] / [-3.57, -0.18]); at 2 pi/s the minimum matches to 0.01 N·m. Tracking within 0.04 deg, any controller must supply tau = J theta_d'' + g(theta_d): the link plus 0.7 kg at 244 mm has J = 0.061 kg·m² and theta_d'' reaches (pi/36) omega^2 = 13.8 rad/s² at 4 pi/s, so tau swings 0.84 N·m around g = -2.9 to -3.1 N·m and must reach about -4.2 N·m; PID reaches the same (-4.26). tau_hat >= -3.57 N·m at 3 and 4 pi/s is not consistent with tracking theta_d on the Appendix's link and load; the paper's proposed controller tracked less well there (MAE 0.27 deg)."
    claim: "tau_hat of the proposed controller never below -3.57 N·m in all three tests (1.8-6 s, the steady motion)"
    where: "Sec. IV Exp 2, Table III"
    value: "exp2[omega=12.566370614359172].proposed.tau_hat_min_nm_window"
    check: "min(exp2[omega=6.283185307179586].proposed.tau_hat_min_nm_window, exp2[omega=9.42477796076938].proposed.tau_hat_min_nm_window, value) >= paper"
  - id: exp2.tau_others_lower.3pi
    claim: "PID's and kinematics' tau_hat reach more negative values than the proposed one at 3 pi/s"
    where: "Sec. IV Exp 2, Table III"
    check: "max(exp2[omega=9.42477796076938].pid.tau_hat_min_nm_window, exp2[omega=9.42477796076938].kinematics.tau_hat_min_nm_window) < exp2[omega=9.42477796076938].proposed.tau_hat_min_nm_window"
  - id: exp2.tau_others_lower.4pi
    claim: "PID's and kinematics' tau_hat reach more negative values than the proposed one at 4 pi/s"
    where: "Sec. IV Exp 2, Table III"
    check: "max(exp2[omega=12.566370614359172].pid.tau_hat_min_nm_window, exp2[omega=12.566370614359172].kinematics.tau_hat_min_nm_window) < exp2[omega=12.566370614359172].proposed.tau_hat_min_nm_window"
  - id: exp2.min_tension.proposed
    why: "The tensions follow from the torque the motion needs: F = F_p -+ tau/(2 dl/dtheta) with F_p = 24 N and dl/dtheta = n d = 0.124 m/rad, so tau = -4.23 N·m at 4 pi/s leaves 6.9 N (3 pi/s: 8.8 N, 2 pi/s: 10.2 N). 10.65 N at every speed needs |tau| <= 3.3 N·m, the same inconsistency as exp2.tau_floor.window."
    claim: "the proposed controller's minimum cable tension is 10.65 N (above F_0) in all three tests"
    where: "Sec. IV Exp 2"
    value: "exp2[omega=12.566370614359172].proposed.min_tension_n_window"
    paper: 10.65
    check: "min(exp2[omega=6.283185307179586].proposed.min_tension_n_window, exp2[omega=9.42477796076938].proposed.min_tension_n_window, exp2[omega=12.566370614359172].proposed.min_tension_n_window) >= 10"
  - id: exp2.min_tension.others
    claim: "PID's and kinematics' minimum tensions fall below F_0 = 10 N (about 9 N) at 4 pi/s"
    where: "Sec. IV Exp 2"
    value: "exp2[omega=12.566370614359172].pid.min_tension_n_window"
    paper: 9
    check: "max(exp2[omega=12.566370614359172].pid.min_tension_n_window, exp2[omega=12.566370614359172].kinematics.min_tension_n_window) < 10"
  - id: exp3.sigma_saturated
    claim: "sigma(tau_R) saturates each time the joint moves rapidly"
    where: "Sec. IV Exp 3, Fig. 8a"
    value: "exp3.proposed.sigma_saturated_s"
    check: "exp3.proposed.sigma_saturated_s > 0"
  - id: exp3.less_overshoot
    claim: "theta overshoots less with the proposed controller"
    where: "Sec. IV Exp 3, Fig. 7a"
    check: "exp3.proposed.overshoot_deg < exp3.pid.overshoot_deg"
  - id: exp3.smaller_tau_range
    claim: "the range of tau_hat is smaller with the proposed controller"
    where: "Sec. IV Exp 3, Fig. 7b"
    check: "exp3.proposed.tau_hat_span_nm < exp3.pid.tau_hat_span_nm"
  - id: exp3.min_tension.proposed
    why: "Holding 0.7 kg at 0-6 deg takes tau_hat = -3.15 N·m, which leaves the slack-side cable at F_p - |tau|/(2 n d) = 24 - 3.15/0.248 = 11.3 N: the paper's 11.08 N is that static tension minus 0.2 N, i.e. a realised torque at most 0.06 N·m beyond the static one on the slackening side during the steps. Saturation means sigma = -+13.8 N·m, which the cable loop realises as k/kbar 13.8 = 9 N·m: q_d jumps by up to (13.8 + 3.15)/(2 kbar rho n d) = 5.0 deg of drum and the drive follows within about 5 ms (its slow pole K1/K2 = 201 rad/s) against 16 ms of saturation per step, so a cable slackens (0 N). Step shape (each 2-deg step blended by a cosine over a rise time): rise 0 / 0.02 / 0.05 / 0.07 / 0.085 / 0.1 / 0.15 / 0.2 / 0.3 s gives sigma saturated 99 / 116 / 52 / 0 / 0 / 0 / 0 / 0 / 0 ms and a minimum tension after the first step of 0 / 0 / 0 / 0 / 2.5 / 4.7 / 8.4 / 9.7 / 10.5 N: steps fast enough to saturate sigma slacken a cable, steps slow enough to keep 11 N do not saturate it (max |tau_R| 4.8 N·m at 0.3 s). The 25 ms q_d' filter (0 / 25 / 100 ms) and the differentiator (L = 5000 / 50000) leave 0 N: they shape the velocity feed-forward, not the set-point jump. A slower drive (K1 = 13.3 instead of 213.3, see exp4.q_tilde.3nm) also leaves 0 N. So no step shape, filter or drive bandwidth gives both the saturation and 11.08 N. (The run also starts with the 0.7 kg released at t = 0: 6.9 N at 0.03 s, under any reference.)"
    claim: "minimum cable tension 11.08 N with the proposed controller (above F_0)"
    where: "Sec. IV Exp 3"
    value: "exp3.proposed.min_tension_n"
    check: "value >= 10"
  - id: exp3.min_tension.pid
    why: "PID's 9.08 N is the static 11.3 N (see exp3.min_tension.proposed) minus 2.2 N, a realised torque 0.55 N·m beyond the static one; an ideal 2-deg step asks PID for Kp 2 deg = 33 N·m and it realises up to |tau_hat| = 11.4 N·m, slackening a cable (0 N). Blending the steps over 0.2 / 0.3 s keeps PID at 9.5 / 10.5 N, close to the paper, but such steps do not saturate the proposed controller's sigma (max |tau_R| 5.4 / 4.8 N·m). The paper's pair (11.08 N for the proposed controller with sigma saturated, 9.08 N for PID) has no step shape in the sim; with both at 0 N the sim cannot order them."
    claim: "minimum cable tension 9.08 N with PID (below F_0 = 10 N)"
    where: "Sec. IV Exp 3"
    value: "exp3.pid.min_tension_n"
    check: "value < 10 and exp3.pid.min_tension_n < exp3.proposed.min_tension_n"
  - id: exp4.moves_away
    claim: "dragged, the joint moves away from theta_d = 0 in both directions (sigma saturated)"
    where: "Sec. IV Exp 4, Fig. 9"
    check: "exp4[tau_m=3].proposed.theta_min_deg < -5 and exp4[tau_m=3].proposed.theta_max_deg > 5"
  - id: exp4.within.5nm
    claim: "|tau_hat| < tau_m throughout at tau_m = 5 N·m"
    where: "Sec. IV Exp 4, Fig. 9b"
    value: "exp4[tau_m=5].proposed.tau_exceed_max_nm"
    check: "exp4[tau_m=5].proposed.tau_exceed_s == 0"
  - id: exp4.within.7nm
    claim: "|tau_hat| < tau_m throughout at tau_m = 7 N·m"
    where: "Sec. IV Exp 4, Fig. 9c"
    value: "exp4[tau_m=7].proposed.tau_exceed_max_nm"
    check: "exp4[tau_m=7].proposed.tau_exceed_s == 0"
  - id: exp4.slightly_out.3nm
    why: "With the ideal rig the bound holds exactly: tau_hat stays in [-2.88, 2.10] N·m at tau_m = 3 (the realised torque is k/kbar sigma with kbar > k, eq. 19). With the rig's non-idealities on (exp4.slightly_out.3nm.rig) tau_hat goes out by 0.003 N·m for 12 ms, the paper's 'slightly'; the excursion comes from the 2 ms delay and the drum's Coulomb friction, not from a 1-deg q_tilde (see exp4.q_tilde.3nm)."
    claim: "at tau_m = 3 N·m tau_hat sometimes goes slightly out of bounds (by less than 10 % of tau_m)"
    where: "Sec. IV Exp 4, Fig. 9a"
    value: "exp4[tau_m=3].proposed.tau_exceed_max_nm"
    check: "0 < exp4[tau_m=3].proposed.tau_exceed_max_nm < 0.3"
  - id: exp4.slightly_out.3nm.rig
    claim: "with the rig's non-idealities on, tau_hat at tau_m = 3 N·m goes slightly out of bounds, and stays within at 5 N·m"
    where: "Sec. IV Exp 4, Fig. 9a (non-idealities: Sec. IV's sensors, with assumed friction and a 2 ms delay)"
    value: "exp4[tau_m=3, joint_encoder_bits=@sensors.joint_encoder_bits, motor_encoder_counts=@sensors.motor_encoder_counts, tension_resolution_n=@sensors.tension_resolution, joint_coulomb_nm=0.1, motor_coulomb_nm=0.05, drive_delay_ms=2].proposed.tau_exceed_max_nm"
    check: "0 < value < 0.3 and exp4[tau_m=5, joint_encoder_bits=@sensors.joint_encoder_bits, motor_encoder_counts=@sensors.motor_encoder_counts, tension_resolution_n=@sensors.tension_resolution, joint_coulomb_nm=0.1, motor_coulomb_nm=0.05, drive_delay_ms=2].proposed.tau_exceed_s == 0"
  - id: exp4.q_tilde.3nm
    why: "The paper's K1 = 213.3 N·m/rad and K2 = 1.06 on the drum's J_rho = 1.5e-4 kg·m² give a drive whose slow pole is K1/K2 = 201 rad/s: |q_tilde| peaks at 0.27 deg (at the start; 0.23 deg after 1.5 s; 0.27 deg with the rig's non-idealities). Taking a lower drive bandwidth as the paper's explanation suggests (non-idealities on, K1 lowered as a stand-in for the real drive's limits): K1 = 53.3 (50 rad/s) gives 0.40 deg and tau_hat out by 0.064 N·m at tau_m = 3, within at 5; K1 = 13.3 (12.5 rad/s) gives 1.10 deg (the paper's 'about 1 degree') and tau_hat out by 0.52 N·m for 1.2 s at 3 N·m, within at 5 N·m, the picture of Fig. 9, but the same drive makes Exp 1 (0.7 kg) miss by 4.4 deg MAE against Table I's 0.012 deg and still slackens the cables in Exp 3. Raising K2 instead is unstable at the 10 kHz drive rate (K2 = 4.24: K2 T / J_rho = 2.8 > 2). A longer PC-to-drive latency instead of the rig claim's 2 ms does the same: 5 ms gives 1.28 deg after 1.5 s and tau_hat out by 0.40 N·m for 2.1 s at 3 N·m, within at 5 and 7 N·m, but makes the proposed controller saturate for 8.4 s in Exp 1 without load (MAE 0.34 deg against Table I's 0.010) and PID diverge there (2.9 s) and in Exp 5. No drive bandwidth or latency consistent with Table I gives 1 deg; the default keeps the paper's gains and the assumed 2 ms."
    claim: "the motor position error |q_tilde| reaches about 1 degree at tau_m = 3 N·m"
    where: "Sec. IV Exp 4, Fig. 8b"
    value: "exp4[tau_m=3].proposed.q_tilde_max_deg"
    paper: 1.0
    check: "0.5 <= value <= 2"
  - id: exp5.stick_held
    why: "Held at the stick, theta_tilde reaches 10 deg (theta_d goes down to 3 deg), so sigma sits at -tau_m = -5.7 N·m and the link presses with the realised torque minus gravity: k/kbar tau_m = 3.72 N·m with the true f_kin known (calibration oracle), 4.54 N·m with the ideal one (its error adds 0.8 N·m), against |g(14.74 deg)| = 1.29 N·m without load. At a contact r from the joint the stick bears (|tau| - |g|)/r: at the tip (r = 0.27 m, the largest lever) 9.0 N (oracle) or 12.0 N (sim 12.1 N held, 13.4 N peak at impact), nearer the joint more (it grows as 1/r); the stick bears 1.2-3 N at its free end. A load lowers the force but raises |g|, and the held -2.1 N·m caps |g| at 2.1 N·m (a load of at most 0.31 kg: |g(14.74 deg)| = 2.07 N·m at 0.3 kg), which still leaves (3.72 - 2.1)/0.27 = 6.0 N (oracle) or 9.0 N at the tip; the loads that would spare a 3 N stick statically (0.62 kg oracle, 0.93 kg none) contradict the held -2.1 N·m, and even 0.7 kg (oracle: 2.2 N held, 3.75 N at impact) or 0.95 kg (none) break it at impact. The stick at 8 deg (the contact window 12-15 s read literally) gives 12.2 N. The held -2.1 N·m is exactly the sim's breaking point of a 3 N stick at the tip (-1.29 - 3 x 0.27); holding there needs the realised torque to be 0.37 of tau_m (k = 17 N/mm, not 'about 30') or a standing motor error of 0.73 deg (K1 q_tilde = 2.7 N·m at the drum, 9 x its static cable load of 0.29 N·m; in a static hold (14b) drives q_tilde to 0, sim 0.02 deg). No contact point, strength in 1.2-3 N or load holds the stick under the controller's own bound."
    claim: "the proposed controller stops the link at the stick; the stick holds"
    where: "Sec. IV Exp 5, Figs. 10a, 11a"
    value: "exp5.proposed.stick_peak_force_n"
    check: "not exp5.proposed.stick_broken"
  - id: exp5.stick_broken_by_pid
    claim: "with PID the joint keeps moving and the stick breaks"
    where: "Sec. IV Exp 5, Figs. 10b, 11b"
    value: "exp5.pid.stick_peak_force_n"
    check: "exp5.pid.stick_broken"
  - id: exp5.tau_hat.proposed
    claim: "held at the stick, tau_hat stays at about -2.1 N·m (proposed)"
    where: "Sec. IV Exp 5, Fig. 10a"
    value: "exp5.proposed.tau_hat_min_nm"
    paper: -2.1
    check: "abs(value - paper) <= 0.2"
  - id: exp5.tau_hat.pid
    why: "In the sim PID breaks the stick at tau_hat = -2.10 N·m (3 N at the tip, 0.27 m, beyond g = -1.29 N·m), after which the link moves on freely and tau_hat never reaches -2.5 N·m. The paper's -2.5 N·m before the break means its stick bore (2.5 - 1.29)/0.27 = 4.5 N at the tip, above the stated 1.2-3 N; a contact nearer the joint needs more (4.5 N x 0.27/r), and a load that lowers the force contradicts the proposed controller's held -2.1 N·m (see exp5.stick_held)."
    claim: "with PID tau_hat quickly goes to -2.5 N·m, beyond the proposed controller's"
    where: "Sec. IV Exp 5, Fig. 10b"
    value: "exp5.pid.tau_hat_min_nm"
    paper: -2.5
    check: "abs(value - paper) <= 0.2 and value < exp5.proposed.tau_hat_min_nm - 0.2"
