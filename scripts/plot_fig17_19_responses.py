#!/usr/bin/python3
"""Paper Fig 17-19: the open-loop responses in cruise, from a converge result JSON (tandem
converge configs/wigeon.json -o result.json) whose cruise_dynamics section has "responses": the
outputs dynamics.response.time_s and dynamics.response.<response>.<state> (V in m/s, angles in
rad, rates in rad/s) with the amplitudes dynamics.response.elevator_step_rad, rudder_pulse_rad,
aileron_pulse_rad and pulse_duration_s.
Writes three figures, OUT_PREFIX followed by the figure number:
  OUT_PREFIX17.png  V, alpha, theta, q after a step elevator input (Fig 17)
  OUT_PREFIX18.png  beta, phi, p, r after a rudder pulse (Fig 18)
  OUT_PREFIX19.png  beta, phi, p, r after an aileron pulse (Fig 19: the paper's caption says
                    rudder, its text III.E and the figure's p peak an aileron input)
Usage: plot_fig17_19_responses.py result.json report/fig   (writes report/fig17.png ...)"""
import json

from plot_common import arguments, plt, save

SYMMETRIC = [("V_m_s", r"$V$ [m/s]"), ("alpha_rad", r"$\alpha$ [rad]"),
             ("theta_rad", r"$\theta$ [rad]"), ("q_rad_s", r"$q$ [rad/s]")]
ASYMMETRIC = [("beta_rad", r"$\beta$ [rad]"), ("phi_rad", r"$\phi$ [rad]"),
              ("p_rad_s", r"$p$ [rad/s]"), ("r_rad_s", r"$r$ [rad/s]")]

result_path, prefix = arguments("RESULT.json OUT_PREFIX")
with open(result_path) as f:
    outputs = json.load(f)["outputs"]
if "dynamics.response.time_s" not in outputs:
    raise SystemExit("error: the result has no dynamics.response.* outputs: add a \"responses\" "
                     "object to the cruise_dynamics section")
time = outputs["dynamics.response.time_s"]
pulse_s = outputs["dynamics.response.pulse_duration_s"]
amplitude = {k: outputs[f"dynamics.response.{k}_rad"]
             for k in ("elevator_step", "rudder_pulse", "aileron_pulse")}
figures = [
    (17, "elevator_step", SYMMETRIC,
     f"a step elevator input of {amplitude['elevator_step']:g} rad"),
    (18, "rudder_pulse", ASYMMETRIC,
     f"a rudder pulse of {amplitude['rudder_pulse']:g} rad for {pulse_s:g} s"),
    (19, "aileron_pulse", ASYMMETRIC,
     f"an aileron pulse of {amplitude['aileron_pulse']:g} rad for {pulse_s:g} s"),
]
for number, response, states, what in figures:
    fig, axes = plt.subplots(2, 2, figsize=(10, 6.5), sharex=True)
    for ax, (state, label) in zip(axes.flat, states):
        ax.plot(time, outputs[f"dynamics.response.{response}.{state}"])
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("time [s]")
    fig.suptitle(f"Open-loop response to {what} (paper Fig {number})")
    save(fig, f"{prefix}{number}.png")
