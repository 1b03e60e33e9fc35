"""The figures' look: sizes (inches), line widths and marker areas (points), font sizes and
drawing order, shared by every figure of a study.

A style sheet, not a law: mutmut leaves module constants alone, and the tests check what each
figure shows (its data, colours, labels and axes), not these."""

from __future__ import annotations

# text
TITLE = dict(fontsize=9)
SMALL_TITLE = dict(fontsize=8)
TEXT = dict(fontsize=8)  # legends and labels
SMALL = dict(fontsize=7)  # the smaller legends
OUTSIDE = dict(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
# marks and lines
MARK = dict(s=40, zorder=5)  # a non-converged case's cross, a failed case's triangle
POINT = dict(s=30)
STAR = dict(s=70)
CURVE = dict(lw=1)
STEP = dict(lw=1.2)
REFERENCE = dict(lw=0.8, ls="--")
GUIDE = dict(lw=0.6, ls=":")  # the hex peaks, the law's breakpoints, s = 0
MARKER = dict(lw=0.6, ls="--")  # s = 1
ZERO = dict(color="0.6", lw=0.6)
FLOOR = dict(color="k", lw=1.5)  # the wall under a packing
LINKS = dict(linewidths=0.8, zorder=3)  # a chain's links over its grains
EDGES = dict(zorder=1)  # a network's edges under its nodes
NODES = dict(zorder=2, linewidths=0)
COLORBAR = dict(shrink=0.8)
# sizes
PANEL = dict(figsize=(5, 3.6))
WIDE_PANEL = dict(figsize=(5.6, 3.8))
LAW_PANEL = dict(figsize=(5, 3.4))
FRONT_PANEL = dict(figsize=(5.6, 3.6))
ORDER_PANELS = dict(figsize=(9, 3.6))
SIZE_PANELS = dict(figsize=(10, 3.8))
RDF_PANEL = (5, 2.8)  # inches per panel
DEFINITION_PANEL = (5.4, 3.8)  # inches per panel
DISTRIBUTION_PANEL = (4.6, 3.6)  # inches per panel
PICTURE_WIDTH = 5.0  # inches of one case picture
CHAINS_WIDTH = 6.0  # inches of one packing's chains alone
INDENTER_BAND = 0.6  # the indenter's drawn thickness [d]
