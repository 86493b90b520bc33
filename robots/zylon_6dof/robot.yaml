# 6-DOF cable-driven hyper-redundant arm with Zylon PBO cables (paper 003, De Mari Casareto Dal
# Verme et al., ISA Trans. 2023; robot of Ludovico et al. 2021, ref. [47]).
# Every number carries its unit and its source, or says why it is an assumption.
# Per-module lists are ordered from the base (J1) to the tip (J6).

name: zylon_6dof
title: "6-DOF Zylon-cable hyper-redundant arm (paper 003)"

arm:
  module_mass: {value: [2.16, 2.16, 1.55, 1.55, 1.3, 1.3], unit: kg, source: "Table 2, m"}
  module_com: {value: [197, 197, 170, 170, 136, 136], unit: mm, source: "Table 2, CoM (from the module's joint axis, along the link)"}
  link_length: {value: [500, 500, 500, 500, 500, 500], unit: mm, source: "Table 2, l (link)"}
  pulley_radius: {value: [55, 55, 55, 55, 55, 55], unit: mm, source: "Table 2, r; R = diag(r_i), Section 2.6.1"}
  cable_length: {value: [1.0, 1.5, 2.0, 2.5, 2.9, 3.4], unit: m, source: "Table 2, l (cable); L = diag(2/l_i), eq. (2)"}
  joint_limit: {value: 1.0471975511965976, unit: rad, source: "Section 2.6.2, joint limits [-pi/3, pi/3]"}
  gravity: {value: 9.81, unit: m/s², source: "assumption: standard gravity, in the plane of motion (Section 2.6.1: planar arm)"}
  inertia_model: {value: solid_cylinder, unit: "-", source: "assumption: Table 2 gives no link inertia; each module is taken as a uniform solid cylinder of the pulley radius and the link length about its CoM, I_yy = m(3r^2 + l^2)/12"}

cable:
  # Four-element (Burgers) model of Zylon PBO, Table 1: spring k1 in series with damper c2 and a
  # Kelvin-Voigt pair (k3 || c3). Stiffnesses are per unit strain (N), dampings per unit strain rate (N·s).
  k1: {value: 2.933e+5, uncertainty: 1.73e+4, unit: N, source: "Table 1, K_1"}
  c2: {value: 5.78e+9, uncertainty: 1.33e+9, unit: N·s, source: "Table 1, c_2"}
  k3: {value: 7.67e+6, uncertainty: 1.74e+6, unit: N, source: "Table 1, K_3"}
  c3: {value: 9.08e+7, uncertainty: 2.23e+7, unit: N·s, source: "Table 1, c_3"}
  pretension: {value: 1500, unit: N, source: "assumption: not given in the paper; used only to draw each cable half's tension (F_pre +/- k1*sigma1/2) and flag a half that would go slack; the paper's model is linear in the net force and has no slack"}

# The paper's controller reads the full state x = (sigma1, sigma2, q, q_dot) exactly and acts in
# continuous time (its Simulink model; Section 4). The console's default sensing is that
# (`sensing: continuous`); `sensing: sampled` reads a measurement once per plant step with these
# resolutions and holds the command over the step (zero-order hold).
sensors:
  joint_encoder_bits: {value: 20, unit: bit, source: "assumption: the paper gives no sensors; a 20-bit absolute joint encoder"}
  tension_resolution: {value: 0.1, unit: N, source: "assumption: a load cell per cable, 0.1 N; the strains are read as tension / K_1 (Table 1), sigma2 as well (the paper's full-state assumption)"}

controller:
  kp3: {value: [1, 1, 1, 1, 1, 1], unit: m/(s·rad), source: "Section 4.2, K_p3 = I"}
  kp4: {value: [1, 1, 1, 1, 1, 1], unit: m/rad, source: "Section 4.2, K_p4 = I"}

experiment:
  hold: {value: 30, unit: s, source: "Section 2.6.2: the initial configuration is held for 30 s"}
  step_interval: {value: 30, unit: s, source: "Section 2.6.2: the first eight intervals are 30 s long"}
  last_interval: {value: 105, unit: s, source: "Section 2.6.2: the last two intervals are 105 s long"}
  steps: {value: 9, unit: "-", source: "Section 2.6.2: nine steps"}
  step_amplitude: {value: 0.25, unit: rad, source: "Section 2.6.2: steps drawn in [-0.25, 0.25] rad"}

# The claims ledger of Sections 2.6.2 and 4 (format: cdm_console/claims/ledger.py). The default run
# is the paper's simulation: plant = controller's model (Table 1's mean cable parameters in both).
# The variant with cable_draw=true draws the plant's cables within Table 1's uncertainty.
claims:
  - id: random_steps.error_below_1e-3
    claim: "the joint error falls below 1e-3 rad at every equilibrium (plant = model, as in the paper)"
    where: "Section 2.6.2, Figs. 5-6"
    value: "random_steps.full_state.final_err_max_rad"
    paper: 0.001
    check: "value < paper"
  - id: random_steps.v_non_increasing
    claim: "the Lyapunov function V never increases along a step (plant = model)"
    where: "Section 3, eqs. (20)-(25); Fig. 8"
    value: "random_steps.full_state.v_increase_max"
    check: "value <= 1e-9"
  - id: random_steps.condition_46
    claim: "the gains satisfy condition (46)"
    where: "Section 4.2, eq. (46)"
    check: "random_steps.full_state.gains_satisfy_46"
  - id: random_steps.drawn_cables.error_below_1e-3
    why: "With true cables drawn within Table 1's uncertainty the controller's N_x(q*) of (15) uses the mean K_1, K_3, c_2, c_3: the equilibrium strains it commands differ from the ones that hold g(q*) on the drawn cables, and u* of (14) is the mean creep rate of c_2, so the anchors creep at a slightly wrong rate; the arm settles at a steady offset above the 1e-3 criterion: 1.39e-3 rad at the worst equilibrium with cable_seed 1 (this run), 1.86e-3 and 3.27e-3 rad with seeds 2 and 3; the law has no integral action to remove it, so the 2 % settling band is never reached (settling time = the whole interval, 30 s; 105 s with seed 3)."
    claim: "with the plant's cables drawn within Table 1's uncertainty the error still falls below 1e-3 rad"
    where: "Section 2.6.2 (the paper simulates plant = model only; this variant tests the robustness it implies)"
    value: "random_steps[cable_draw=true].full_state.final_err_max_rad"
    paper: 0.001
    check: "value < paper"
  - id: random_steps.drawn_cables.v_non_increasing
    why: "V of (20)-(25) is built on the model's cable parameters and target x*; with drawn cables the plant's equilibrium is not x*, so V tends to a positive value and rises toward it after its initial fall: by 0.082 of V at the step with cable_seed 1 (this run), 0.106 and 0.142 with seeds 2 and 3; the proof's V-dot <= 0 assumes plant = model."
    claim: "with drawn cables V still never increases along a step"
    where: "Section 3 (the paper's proof assumes the model's cable parameters)"
    value: "random_steps[cable_draw=true].full_state.v_increase_max"
    check: "value <= 1e-9"
  - id: random_steps.sampled.error_below_1e-3
    claim: "with the full state sampled at the plant step (1 kHz, 20-bit encoders, 0.1 N tension readings, command held) the error still falls below 1e-3 rad"
    where: "Section 4 (the paper's law is continuous-time full-state feedback; this variant tests what sampling does)"
    value: "random_steps[sensing=sampled].full_state.final_err_max_rad"
    paper: 0.001
    check: "value < paper"
    why: "The closed loop with the (46) gains has lightly damped cable modes up to about 1000 rad/s (real part about -8.6/s). A sample-and-hold plus the differenced joint rate add a lag of about one sample h, i.e. a phase of about omega h at omega = 1000 rad/s, which cancels that damping once omega^2 h > 2 x 8.6/s, h > ~17 us. Measured: 1 kHz (plant_substeps 10) diverges at 0.1 s; 20 kHz diverges at 2.3 s; 50 kHz (20 us) and 100 kHz stay stable (ideal resolution, short schedule). The paper simulates continuous-time feedback only; the law needs a delay-free state."
