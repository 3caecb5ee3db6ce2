"""Matplotlib figures (Agg backend, PNG) of the analysis front."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import FuncFormatter, NullFormatter  # noqa: E402
import scipy.signal  # noqa: E402

from . import iso2631  # noqa: E402
from .frequency import OUTPUT_CHANNELS, SEAT_DIRECTIONS  # noqa: E402

DPI = 110
CHANNEL_LABEL = {
    "x1": "x1 (seat contact, fore-aft)", "z1": "z1 (seat contact, vertical)",
    "theta1": "theta1 (trunk pitch)", "theta2": "theta2 (head pitch)", "s3": "s3 (viscera)",
    "head_x": "head fore-aft", "head_z": "head vertical",
}
INPUT_UNIT = {"xs": "m", "zs": "m", "thetas": "rad"}
OUTPUT_UNIT = {"x1": "m", "z1": "m", "theta1": "rad", "theta2": "rad", "s3": "m", "head_x": "m", "head_z": "m"}


def _light_log_axes(ax):
    """No minor tick labels (matplotlib's log minor labelling is slow and cluttered)."""
    ax.xaxis.set_minor_formatter(NullFormatter())
    lo, hi = ax.get_ylim()
    if ax.get_yscale() == "log" and lo > 0 and hi / lo < 10:  # less than a decade: label minors
        ax.yaxis.set_minor_formatter(FuncFormatter(lambda v, _: f"{v:.2g}"))
        ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:.2g}"))
    else:
        ax.yaxis.set_minor_formatter(NullFormatter())
    ax.grid(True, which="major", alpha=0.35)
    ax.grid(True, which="minor", alpha=0.12)


def _save(fig, path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def transmissibility(path, f, direction: str, open_loop: dict, closed_loop: dict,
                     measured_open=None, measured_closed=None, channels=OUTPUT_CHANNELS) -> Path:
    """|T| open vs closed loop for one seat direction, one panel per output channel; optional
    FMU-measured points (dicts channel -> (f, complex))."""
    n = len(channels)
    cols = 4
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.0 * cols, 3.0 * rows), squeeze=False)
    for ax, ch in zip(axes.flat, channels):
        ax.loglog(f, np.abs(open_loop[ch]), color="tab:red", lw=1.3, label="open loop (analytic)")
        ax.loglog(f, np.abs(closed_loop[ch]), color="tab:blue", lw=1.3, label="closed loop (analytic)")
        if measured_open is not None and ch in measured_open:
            fm, v = measured_open[ch]
            ax.loglog(fm, np.abs(v), "o", ms=3.5, mfc="none", color="tab:red", label="open loop, FMU")
        if measured_closed is not None and ch in measured_closed:
            fm, v = measured_closed[ch]
            ax.loglog(fm, np.abs(v), "s", ms=3.2, mfc="none", color="tab:blue", label="closed loop, FMU")
        ax.set_title(f"{CHANNEL_LABEL.get(ch, ch)} / {direction}", fontsize=9)
        ax.set_xlabel("frequency [Hz]", fontsize=8)
        ax.set_ylabel(f"[{OUTPUT_UNIT.get(ch, '')}/{INPUT_UNIT[direction]}]", fontsize=8)
        _light_log_axes(ax)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower right", fontsize=8, ncol=2)
    fig.suptitle(f"Seat-to-body transmissibility, seat input {direction}", fontsize=11)
    fig.subplots_adjust(left=0.06, right=0.99, bottom=0.12, top=0.9, wspace=0.32, hspace=0.45)
    return _save(fig, path)


def apparent_mass(path, f, curves: dict, measured: dict | None = None, peaks: dict | None = None) -> Path:
    """Apparent mass |M(f)| panels: curves = {panel: {label: complex array}}, measured =
    {panel: {label: (f, complex)}}, peaks = {panel: [(f, value, text)]}."""
    panels = list(curves)
    fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 3.8), squeeze=False)
    colors = {"open loop": "tab:red", "closed loop": "tab:blue"}
    for ax, panel in zip(axes.flat, panels):
        for label, v in curves[panel].items():
            ax.semilogx(f, np.abs(v), color=colors.get(label), lw=1.4, label=f"{label} (analytic)")
        for label, (fm, v) in (measured or {}).get(panel, {}).items():
            ax.semilogx(fm, np.abs(v), "o", ms=4, mfc="none", color=colors.get(label), label=f"{label}, FMU")
        for fp, vp, text in (peaks or {}).get(panel, []):
            ax.annotate(text, (fp, vp), textcoords="offset points", xytext=(6, 6), fontsize=8)
            ax.plot([fp], [vp], "k+", ms=8)
        unit = "kg m²" if "pitch" in panel else "kg"
        ax.set_title(panel, fontsize=10)
        ax.set_xlabel("frequency [Hz]")
        ax.set_ylabel(f"|apparent {'inertia' if 'pitch' in panel else 'mass'}| [{unit}]")
        _light_log_axes(ax)
        ax.legend(fontsize=7)
    fig.tight_layout()
    return _save(fig, path)


def road_time_histories(path, t, signals: dict, title: str = "") -> Path:
    """signals = {panel: {label: array}} over the common time axis t."""
    panels = list(signals)
    fig, axes = plt.subplots(len(panels), 1, figsize=(10, 2.0 * len(panels)), sharex=True, squeeze=False)
    for ax, panel in zip(axes.flat, panels):
        for label, y in signals[panel].items():
            ax.plot(t, y, lw=0.7, label=label)
        ax.set_ylabel(panel, fontsize=8)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
        ax.tick_params(labelsize=7)
    axes.flat[-1].set_xlabel("time [s]")
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return _save(fig, path)


def psd(path, fs: float, signals: dict, title: str = "", fmax: float = 50.0, nperseg: int | None = None) -> Path:
    """Welch PSDs: signals = {panel: {label: array}}."""
    panels = list(signals)
    fig, axes = plt.subplots(1, len(panels), figsize=(4.6 * len(panels), 3.6), squeeze=False)
    for ax, panel in zip(axes.flat, panels):
        for label, y in signals[panel].items():
            n = nperseg or min(len(y), int(8 * fs))
            fr, p = scipy.signal.welch(y, fs=fs, nperseg=n)
            keep = (fr > 0) & (fr <= fmax)
            ax.loglog(fr[keep], p[keep], lw=1.0, label=label)
        ax.set_title(panel, fontsize=9)
        ax.set_xlabel("frequency [Hz]")
        ax.set_ylabel("PSD [(m/s²)²/Hz]" if "pitch" not in panel else "PSD [(rad/s²)²/Hz]", fontsize=8)
        _light_log_axes(ax)
        ax.legend(fontsize=7)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return _save(fig, path)


def weightings(path, names=("Wk", "Wd", "We", "Wf"), tables: dict | None = None) -> Path:
    """|W(f)| of the ISO 2631-1 weightings, with the standard's tabulated factors as points."""
    f = np.geomspace(0.02, 200, 800)
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    for name in names:
        line, = ax.loglog(f, iso2631.weighting_magnitude(name, f), lw=1.3, label=name)
        if tables and name in tables:
            ft, vt = tables[name]
            ax.loglog(ft, vt, "o", ms=3, mfc="none", color=line.get_color())
    ax.set_ylim(1e-3, 2)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("|W|")
    _light_log_axes(ax)
    ax.set_title("ISO 2631-1 frequency weightings (lines: analogue filters; points: Table 3/4 factors)", fontsize=9)
    ax.legend()
    fig.tight_layout()
    return _save(fig, path)


def table_png(path, header, rows, title: str = "", col_width: float = 1.25) -> Path:
    """A table rendered as a PNG (for the resonance table in slides or the README)."""
    fig_h = 0.6 + 0.26 * (len(rows) + 1)
    fig, ax = plt.subplots(figsize=(col_width * len(header) + 0.5, fig_h))
    ax.axis("off")
    tab = ax.table(cellText=rows, colLabels=header, loc="center", cellLoc="right")
    tab.auto_set_font_size(False)
    tab.set_fontsize(7.5)
    tab.scale(1, 1.15)
    if title:
        ax.set_title(title, fontsize=9)
    fig.tight_layout()
    return _save(fig, path)


__all__ = ["transmissibility", "apparent_mass", "road_time_histories", "psd", "weightings", "table_png",
           "SEAT_DIRECTIONS"]
