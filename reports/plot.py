#!/usr/bin/python3
"""Draws the PNG figures of reports/ from the JSON data files `ep1d report` writes.

Usage: /usr/bin/python3 reports/plot.py REPORTS_DIR

Reads REPORTS_DIR/data/*.json, writes REPORTS_DIR/*.png. Each figure's data file names its kind (files
without a "kind" hold tables' data and are skipped):
  {"kind": "convergence", "title", "studies": [STUDY...], "fields": [...], "guide_order": 3}
      STUDY is the JSON of `ep1d converge` (cells, h, fields.F.L1, ...) plus a "label".
  {"kind": "profiles", "title", "fields": [...], "reference": {"label", "x", F: [...]},
   "runs": [{"label", "x", F: [...]}], "zoom": [x0, x1] or null}
  {"kind": "work-precision", "title", "points": [{"label", "series", "cpu_s", "error"}]}
Plots only; all numbers come from ep1d. Deterministic output (no timestamps in the images).
"""
import json
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "ep1d"
import matplotlib.pyplot as plt  # noqa: E402

LABELS = {"rho": r"$\rho$ (kg/m$^3$)", "u": r"$u$ (m/s)", "p": r"$p$ (Pa)", "s_xx": r"$s_{xx}$ (Pa)",
          "sigma": r"$\sigma$ (Pa)"}


def convergence(data, out):
    fields = data["fields"]
    fig, axes = plt.subplots(1, len(fields), figsize=(5 * len(fields), 4.2), squeeze=False)
    for ax, field in zip(axes[0], fields):
        for study in data["studies"]:
            h = study["h"]
            err = study["fields"][field][data.get("norm", "L1")]
            fit = study["fields"][field].get("fit_order")
            label = study["label"] + (f" (fit {fit:.2f})" if fit is not None else "")
            ax.loglog(h, err, "o-", label=label)
        guide = data.get("guide_order")
        if guide:
            h0 = data["studies"][0]["h"]
            e0 = data["studies"][0]["fields"][field][data.get("norm", "L1")]
            ax.loglog(h0, [e0[0] * (x / h0[0]) ** guide for x in h0], "k--", label=f"order {guide}")
        ax.set_xlabel("h (m)")
        ax.set_ylabel(f"{data.get('norm', 'L1')} error of {field}")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(data["title"])
    fig.tight_layout()
    fig.savefig(out, dpi=110, format="png", metadata={"Software": None})
    plt.close(fig)


def profiles(data, out):
    fields = data["fields"]
    zoom = data.get("zoom")
    rows = 2 if zoom else 1
    fig, axes = plt.subplots(rows, len(fields), figsize=(4.2 * len(fields), 3.6 * rows), squeeze=False)
    for r in range(rows):
        for ax, field in zip(axes[r], fields):
            ref = data.get("reference")
            if ref:
                ax.plot(ref["x"], ref[field], "k-", lw=1.2, label=ref["label"])
            for run in data["runs"]:
                ax.plot(run["x"], run[field], ".-", ms=2.5, lw=0.7, label=run["label"])
            if r == 1:
                ax.set_xlim(*zoom)
                ax.set_title("zoom", fontsize=9)
            ax.set_xlabel("x (m)")
            ax.set_ylabel(LABELS.get(field, field))
            ax.grid(True, alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.suptitle(data["title"])
    fig.tight_layout()
    fig.savefig(out, dpi=100, format="png", metadata={"Software": None})
    plt.close(fig)


def work_precision(data, out):
    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    series = {}
    for p in data["points"]:
        series.setdefault(p["series"], []).append(p)
    for name, pts in series.items():
        pts.sort(key=lambda q: q["cpu_s"])
        ax.loglog([q["cpu_s"] for q in pts], [q["error"] for q in pts], "o-", label=name)
    ax.set_xlabel("CPU time (s)")
    ax.set_ylabel(data.get("error_label", "L1 error"))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(data["title"])
    fig.tight_layout()
    fig.savefig(out, dpi=110, format="png", metadata={"Software": None})
    plt.close(fig)


KINDS = {"convergence": convergence, "profiles": profiles, "work-precision": work_precision}


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    root = pathlib.Path(argv[1])
    files = sorted((root / "data").glob("*.json"))
    for f in files:
        data = json.loads(f.read_text())
        kind = data.get("kind") if isinstance(data, dict) else None
        if kind is None:
            continue  # a table's data (performance.json, callgrind.json): no figure
        if kind not in KINDS:
            print(f"plot.py: {f}: unknown kind {kind!r}", file=sys.stderr)
            return 2
        out = root / (f.stem + ".png")
        tmp = out.with_suffix(".png.tmp")
        KINDS[kind](data, tmp)
        tmp.replace(out)
        print(f"plot.py: wrote {out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
