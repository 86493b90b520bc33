"""What the console calls each declared parameter: its symbol and a few words, for people.

The code name (`tau_m`) stays the parameter's identity in the CLI, robot files and sessions; the
console shows "τ_m — joint-torque bound" and keeps the code name in the hover text. Indexed
families (one gain per joint or per parameter) are named by a rule; `label_of` says for every
parameter the console can show, and `tests/console/test_labels.py` keeps the table complete.
"""

from __future__ import annotations

import re

LABELS: dict[str, str] = {
    # console
    "speed": "Speed — sim time per wall second",
    "plot_window_s": "Plot window — seconds shown",
    # LIMS elbow: plant truth and non-idealities
    "tau_m": "τ_m — joint-torque bound",
    "load_kg": "m_load — point load at the link end",
    "k_true": "k — true cable stiffness",
    "damping_nms": "B₀ — true joint damping",
    "true_fkin_scale": "True f_kin scale error",
    "true_fkin_offset_mm": "True f_kin offset",
    "true_fkin_ripple_mm": "True f_kin 3θ ripple",
    "joint_encoder_bits": "Joint encoder resolution",
    "motor_encoder_counts": "Motor encoder counts per drum turn",
    "tension_resolution_n": "Tension sensor resolution",
    "joint_coulomb_nm": "Joint Coulomb friction",
    "motor_coulomb_nm": "Motor-drum Coulomb friction",
    "drive_delay_ms": "Drive delay (PC → drive)",
    "drag_amplitude_deg": "Scripted hand: sweep amplitude",
    "drag_period_s": "Scripted hand: sweep period",
    "drag_start_s": "Scripted hand: start time",
    "hand_stiffness": "Hand spring stiffness",
    "hand_damping": "Hand spring damping",
    "stick_enabled": "Stick obstacle in place",
    "stick_angle_deg": "Stick position (joint angle)",
    "stick_break_n": "Stick break force",
    "stick_stiffness": "Stick contact stiffness",
    "plant_substeps": "Plant RK4 steps per drive period",
    # LIMS elbow: reference
    "trajectory": "Reference shape",
    "offset_deg": "θ₀ — angle at t = 0",
    "amplitude_deg": "Amplitude of the reference",
    "ramp_time_s": "T — cosine-ramp half period",
    "omega": "ω — sine angular frequency",
    "step_deg": "Step height",
    "step_period_s": "Time between steps",
    "n_steps": "Number of steps (up, then down)",
    "waypoints": "Waypoints (time_s:angle_deg, …)",
    # LIMS elbow: proposed controller, PID, cable loop, differentiator
    "A": "A — joint-loop position gain",
    "B": "B — joint-loop velocity gain",
    "alpha": "α — weight of s(e) in the adaptive law",
    "P1": "P₁ — adaptation gain for m·e",
    "P2": "P₂ — adaptation gain for m",
    "P3": "P₃ — adaptation gain for m·e² + J_c",
    "kbar": "k̄ — nominal cable stiffness",
    "K1": "K₁ — cable-loop position gain",
    "K2": "K₂ — cable-loop velocity gain",
    "L": "L — differentiator Lipschitz bound",
    "lambda0": "λ̃₀ — differentiator gain",
    "lambda1": "λ̃₁ — differentiator gain",
    "lambda2": "λ̃₂ — differentiator gain",
    "lambda3": "λ̃₃ — differentiator gain",
    "qd_filter_ms": "Low-pass time constant on q̇_d",
    "Kp": "K_p — proportional gain",
    "Kd": "K_d — derivative gain",
    "Ki": "K_i — integral gain",
    # CDSM
    "Lambda": "Λ — sliding-surface slope",
    "pi_hat0_scale": "π̂(0) / π — initial parameter estimate",
    "rho": "ρ — robust-term magnitude",
    "eps1": "ε₁ — boundary layer of |σ|",
    "eps2": "ε₂ — robust-term layer",
    "Lambda1": "Λ₁ — tension-loop slope",
    "K_s": "K_s — tension-loop gain",
    "K_r": "K_r — tension-loop rate gain",
    "T_min": "T_min — lower tension bound",
    "T_max": "T_max — upper tension bound",
    "arc_duration": "Duration of the arc P0P1",
    "line_duration": "Duration of the line P1P2",
    "line_length": "Length of the line P1P2",
    "initial_error": "q(0) − q_d(0) on every joint",
    "routing_error": "Attachment-point error (std)",
    "routing_error_seed": "Seed of the attachment-point errors",
    "capstan_mu": "μ — capstan friction",
    "capstan_model": "Capstan model of the controller",
    "cable_stiffness": "Input-side cable stiffness",
    "joint_friction": "F — true joint viscous friction",
    "plant_step": "Plant integration step",
    "lambda_s": "λ — inverse adaptation rate of the bound",
    "beta0": "β₀ — leakage of π̂",
    "beta": "β — leakage of the bound estimate",
    "varsigma0": "ς₀ — initial uncertainty-bound estimate",
    "pi_proj_range": "Projection box of π̂ (± fraction of π)",
    "pid_start": "Integral at t = 0",
    # Zylon
    "expert_gains": "Expert gains (set K_p1, K_p2 freely)",
    "seed": "Seed of the start and the steps",
    "hold_s": "Hold of the initial configuration",
    "step_interval_s": "Length of the first step intervals",
    "last_interval_s": "Length of the last two intervals",
    "steps": "Number of random steps",
    "step_amplitude": "A — step amplitude",
    "settling_fraction": "Settling band (fraction of the step)",
    "settling_floor": "Smallest settling band",
    "v_tolerance": "Largest relative rise of V before an alarm",
    "cable_draw": "Draw the true cables within Table 1",
    "cable_seed": "Seed of the cable draw",
    "drag_stiffness": "Drag spring stiffness",
    "sensing": "Sensing (continuous or sampled)",
    "kp1": "K_p1 — gain of joint 1",
    "kp2": "K_p2 — gain of joint 2",
}

SUBSCRIPTS = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")

RULES: tuple[tuple[re.Pattern[str], str], ...] = (
    (re.compile(r"^KD_(\d+)$"), "K_D,{i} — damping gain of joint {i}"),
    (re.compile(r"^Kpi_(\d+)$"), "K_π,{i} — inverse adaptation rate of π{sub}"),
    (re.compile(r"^Kp_(\d+)$"), "K_p,{i} — proportional gain of joint {i}"),
    (re.compile(r"^Ki_(\d+)$"), "K_i,{i} — integral gain of joint {i}"),
    (re.compile(r"^Kd_(\d+)$"), "K_d,{i} — derivative gain of joint {i}"),
    (re.compile(r"^kp1_(\d+)$"), "K_p1,{i} — gain of joint {i}"),
    (re.compile(r"^kp2_(\d+)$"), "K_p2,{i} — gain of joint {i}"),
    (re.compile(r"^kp3_(\d+)$"), "K_p3,{i} — position gain of joint {i}"),
    (re.compile(r"^kp4_(\d+)$"), "K_p4,{i} — velocity gain of joint {i}"),
)


def label_of(name: str) -> str | None:
    """The human label of a parameter's code name (None: not named yet)."""
    if name in LABELS:
        return LABELS[name]
    for pattern, template in RULES:
        match = pattern.match(name)
        if match:
            index = match.group(1)
            return template.format(i=index, sub=index.translate(SUBSCRIPTS))
    return None
