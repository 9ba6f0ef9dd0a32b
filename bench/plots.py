"""The benchmark's run-time-against-error plots, drawn with matplotlib (Debian's python3-matplotlib)."""
import math

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

# Identical images have an infinite PSNR; they are drawn on this line, which the plot labels.
PSNR_CAP_DB = 100.0


def scatter(path, series, against):
    """series: {implementation: [(time ratio, PSNR dB, label), ...]}. x: run time as a multiple of
    `against`'s (log axis); y: PSNR against `against`; every point labelled with its scene."""
    figure, axes = plt.subplots(figsize=(12, 8), dpi=100)
    for index, (implementation, points) in enumerate(sorted(series.items())):
        colour = plt.get_cmap("tab10")(index % 10)
        xs = [ratio for ratio, _, _ in points]
        ys = [min(psnr, PSNR_CAP_DB) if not math.isnan(psnr) else 0.0 for _, psnr, _ in points]
        axes.scatter(xs, ys, color=colour, label=implementation, s=28, alpha=0.85)
        for x, y, (_, _, label) in zip(xs, ys, points):
            axes.annotate(label, (x, y), xytext=(3, 3), textcoords="offset points", fontsize=6, color=colour)
    axes.set_xscale("log")
    axes.axvline(1.0, color="grey", linewidth=0.8, linestyle=":")
    axes.axhline(PSNR_CAP_DB, color="grey", linewidth=0.8, linestyle="--")
    axes.text(axes.get_xlim()[1], PSNR_CAP_DB, "identical to %s " % against, ha="right", va="bottom", fontsize=8,
              color="grey")
    axes.set_xlabel("run time / %s run time (log; left of 1 is faster)" % against)
    axes.set_ylabel("PSNR against %s (dB; higher is closer)" % against)
    axes.set_title("Run time against error, each point one scene of the run")
    axes.grid(True, which="both", linewidth=0.3)
    axes.legend(loc="best")
    figure.tight_layout()
    figure.savefig(path)
    plt.close(figure)
