#!/usr/bin/python3
"""Paper Fig 16: the open-loop poles (crosses) and zeros (circles) of the cruise dynamics, from a
converge result JSON (tandem converge configs/wigeon.json -o result.json): the outputs
dynamics.symmetric_eigenvalues_{re,im}_per_s, dynamics.asymmetric_eigenvalues_{re,im}_per_s and
the zeros of every input -> state channel, dynamics.zeros.<input>.<state>.{re_per_s, im_per_s,
count}. Left the symmetric motion (elevator), right the asymmetric (aileron, rudder); the lower
panels magnify the slow modes near the origin; zeros off the upper panels' scale are listed
in them. Poles are named as classify_modes (disciplines/dynamics/modes.cpp) names them.
Usage: plot_fig16_poles.py result.json fig16.png"""
import json

import numpy as np

from plot_common import arguments, plt, save

SLOW_WINDOW_PER_S = 0.1  # half-width of the real axis in the lower panels
INPUTS = {"symmetric": ["elevator"], "asymmetric": ["aileron", "rudder"]}


def mode_names(roots, motion):
    """[(name, root with Im >= 0)] grouped and named as classify_modes does (fastest first)."""
    real = np.abs(roots.imag) <= 1e-9 * np.maximum(1.0, np.abs(roots))
    pairs = sorted(roots[~real & (roots.imag > 0)], key=lambda r: -abs(r))
    reals = sorted(roots[real].real + 0j, key=lambda r: -abs(r))
    if motion == "symmetric":
        if len(pairs) == 2:
            return [("short period", pairs[0]), ("phugoid", pairs[1])]
        if len(pairs) == 1:
            fast = abs(reals[-1]) > abs(pairs[0])
            real_name = "short period" if fast else "phugoid"
            return [(f"{real_name} (aperiodic {i + 1})", r) for i, r in enumerate(reals)] + [
                ("phugoid" if fast else "short period", pairs[0])]
        return [(f"{'short period' if i < 2 else 'phugoid'} (aperiodic {i % 2 + 1})", r)
                for i, r in enumerate(reals)]
    if len(pairs) == 1:
        return [("aperiodic roll", reals[0]), ("Dutch roll", pairs[0]), ("spiral", reals[-1])]
    if len(pairs) == 2:
        return [("Dutch roll", pairs[0]), ("coupled roll-spiral", pairs[1])]
    return list(zip(["aperiodic roll", "Dutch roll (aperiodic 1)", "Dutch roll (aperiodic 2)",
                     "spiral"], reals))


def channel_zeros(outputs, motion):
    """{"input -> state": array of zeros} for the channels of one motion."""
    channels = {}
    for name in sorted(outputs):
        parts = name.split(".")
        if len(parts) == 5 and parts[:2] == ["dynamics", "zeros"] and parts[4] == "count" \
                and parts[2] in INPUTS[motion]:
            prefix = ".".join(parts[:4])
            n = int(outputs[name])
            re, im = outputs[prefix + ".re_per_s"][:n], outputs[prefix + ".im_per_s"][:n]
            channels[f"{parts[2]} -> {parts[3]}"] = np.array(re) + 1j * np.array(im)
    return channels


def describe(z):
    return f"{z.real:.3g}" if z.imag == 0 else f"{z.real:.3g} +- {abs(z.imag):.3g}j"


def draw(ax, poles, modes, channels, window, name_slow):
    """Poles and zeros with |Re| <= window, the modes named (the slow ones, |lambda| below
    SLOW_WINDOW_PER_S, only if name_slow); returns the zeros left out."""
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    outside = []
    for k, (channel, zeros) in enumerate(channels.items()):
        inside = np.abs(zeros.real) <= window
        outside += [f"{channel} at {describe(z)}" for z in zeros[~inside] if z.imag >= 0]
        ax.plot(zeros[inside].real, zeros[inside].imag, "o", mfc="none",
                ms=7 + 2 * (k // len(colours)), color=colours[k % len(colours)],
                label=f"zeros {channel}")
    shown = poles[np.abs(poles.real) <= window]
    ax.plot(shown.real, shown.imag, "kx", ms=9, mew=2, label="poles")
    named = [(name, root) for name, root in modes if abs(root.real) <= window
             and (name_slow or abs(root) > SLOW_WINDOW_PER_S)]
    for k, (name, root) in enumerate(sorted(named, key=lambda m: m[1].real)):
        ax.annotate(name, (root.real, root.imag), textcoords="offset points", fontsize=7,
                    xytext=(4, 6 if k % 2 == 0 else -13))  # alternate: neighbours apart
    ax.axhline(0.0, color="gray", lw=0.6)
    ax.axvline(0.0, color="gray", lw=0.6)
    ax.set_xlim(-window, window)
    ax.set_xlabel("Re [1/s]")
    ax.set_ylabel("Im [rad/s]")
    ax.grid(alpha=0.3)
    return outside


result_path, out = arguments("RESULT.json OUT.png")
with open(result_path) as f:
    outputs = json.load(f)["outputs"]
if "dynamics.symmetric_eigenvalues_re_per_s" not in outputs:
    raise SystemExit("error: the result has no dynamics.*_eigenvalues_* outputs (cruise_dynamics)")
fig, axes = plt.subplots(2, 2, figsize=(12, 8.5))
for column, motion in enumerate(("symmetric", "asymmetric")):
    poles = np.array(outputs[f"dynamics.{motion}_eigenvalues_re_per_s"]) + 1j * np.array(
        outputs[f"dynamics.{motion}_eigenvalues_im_per_s"])
    modes = mode_names(poles, motion)
    channels = channel_zeros(outputs, motion)
    outside = draw(axes[0, column], poles, modes, channels, 1.3 * np.max(np.abs(poles)),
                   False)
    if outside:
        axes[0, column].text(0.01, 0.01, "zeros off scale: " + "; ".join(outside),
                             transform=axes[0, column].transAxes, fontsize=7, wrap=True)
    axes[0, column].set_title(f"{motion} motion")
    axes[0, column].legend(fontsize=7, loc="upper left")
    draw(axes[1, column], poles, modes, channels, SLOW_WINDOW_PER_S, True)
    axes[1, column].set_title(f"{motion} motion, near the origin")
fig.suptitle("Open-loop poles (x) and zeros (o) in cruise (paper Fig 16)")
save(fig, out)
