"""A PNG of a table written by a sphGeoFoam utility (motionInfo, responseSpectrum, newmark):
the first column against the others. The column names are the last '#' line before the data,
separated by two or more spaces.

    plotTable.py TABLE PNG [--title T] [--columns 2,3] [--logx] [--one-panel]
"""
import argparse
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
import sgfcase  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('table')
    ap.add_argument('png')
    ap.add_argument('--title', default='')
    ap.add_argument('--columns', default='', help='1-based, after the first: "1,3"')
    ap.add_argument('--logx', action='store_true')
    ap.add_argument('--one-panel', action='store_true')
    a = ap.parse_args()
    names = []
    with open(a.table) as f:
        for line in f:
            if not line.startswith('#'):
                break
            names = [n for n in re.split(r'\s{2,}', line[1:].strip()) if n]
    data = np.loadtxt(a.table, comments='#', ndmin=2)
    if len(names) != data.shape[1]:
        names = ['column %d' % k for k in range(data.shape[1])]
    cols = [int(c) for c in a.columns.split(',')] if a.columns else list(range(1, data.shape[1]))
    plt = sgfcase.pyplot()
    panels = 1 if a.one_panel else len(cols)
    fig, axes = plt.subplots(panels, 1, sharex=True, figsize=(8, 2.2 * panels + 0.8 if panels > 1 else 4.5),
                             squeeze=False)
    for k, c in enumerate(cols):
        ax = axes[0 if a.one_panel else k][0]
        ax.plot(data[:, 0], data[:, c], lw=0.9, label=names[c])
        if not a.one_panel:
            ax.set_ylabel(names[c])
        ax.grid(alpha=0.3)
        if a.logx:
            ax.set_xscale('log')
    if a.one_panel:
        axes[0][0].legend()
    axes[-1][0].set_xlabel(names[0])
    if a.title:
        axes[0][0].set_title(a.title)
    fig.tight_layout()
    tmp = a.png + '.tmp.png'
    fig.savefig(tmp)
    os.replace(tmp, a.png)


if __name__ == '__main__':
    main()
