"""``arbor explain``: a session report a family can read and a reviewer can check.

The report has two parts, both made from the stored structured traces (never from text
written per scenario):

1. *In plain words*: for each user turn, who spoke (the member's name), when (the simulated
   clock), what they asked, what the robot did and why (its spoken reply and the deciding
   policy in words).
2. *Decision by decision*: per decision, every policy in order with its outcome, the facts it
   used and the groups it left allowed, the facts the decision read, and the tree path.

Markdown (:func:`render_markdown`) or one self-contained HTML file (:func:`render_html`: inline
CSS and SVG, no scripts, fonts or external URLs) that draws each decision's tree
(:func:`tree_svg`) and the emotion reading on the zone grid (:func:`zone_grid_svg`).

One job a module:

- :mod:`.reading`: what the report says, read from the record (who, when, what the robot did
  and why, what needs attention), the words both formats share;
- :mod:`.glossary`: the reviewer's codes and terms linked to their glossary entries;
- :mod:`.markdown`: the markdown report;
- :mod:`.page`: the HTML page, styled by ``report.css``;
- :mod:`.figures`: the SVG figures (the tree, the zone grid).

Example::

    >>> record = Store.open(data_dir).session("last")            # doctest: +SKIP
    >>> html = render_html(record, load_profiles())               # doctest: +SKIP
"""

from __future__ import annotations

from .figures import tree_svg, zone_grid_svg, zone_regions
from .markdown import render_markdown
from .page import render_html
from .reading import did, why

__all__ = [
    "did",
    "render_html",
    "render_markdown",
    "tree_svg",
    "why",
    "zone_grid_svg",
    "zone_regions",
]
