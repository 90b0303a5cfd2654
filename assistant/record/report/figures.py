"""The report's SVG figures: a decision's behaviour tree (:func:`tree_svg`) and the emotion
reading on the zone grid (:func:`zone_grid_svg`, its regions from :func:`zone_regions`)."""

from __future__ import annotations

import math
import textwrap
from html import escape as _E
from itertools import pairwise
from typing import Any

from policy.decision import Decision
from policy.emotion import EmotionGrid
from policy.explain import STATUS_WORDS

STATUS_COLOURS = {
    # status: (fill, stroke, text)
    "SUCCESS": ("#d5f0d5", "#2e7d32", "#123d14"),
    "FAILURE": ("#f9d2d2", "#c62828", "#5c0e0e"),
    "RUNNING": ("#ffe8a8", "#e69500", "#5a3b00"),
    "INVALID": ("#f0f0f0", "#b0b0b0", "#8a8a8a"),
}
ZONE_COLOURS = {"green": "#8fd18f", "yellow": "#ffe66d", "orange": "#ffb35c", "red": "#ef7d7d"}
UNKNOWN_ZONE_COLOUR = "#c8c8c8"


# --- the tree ----------------------------------------------------------------------------

BOX_W = 128
GAP_X = 12
INDENT = 14
LEVEL_GAP = 34
STACK_GAP = 10
LINE_H = 13
PAD = 6
MARGIN = 10
WRAP = 20


def _status(status: Any) -> str:
    status = str(status).upper()
    return status if status in STATUS_COLOURS else "INVALID"


def _visited(status: str) -> bool:
    return _status(status) != "INVALID"


def tree_svg(decision: Decision) -> str:
    """The decision's behaviour tree, top-down: boxes coloured by status, the path taken bold.

    Each node is ``<g class="node status-success on-path">`` (or ``off-path`` for nodes the
    tick did not visit) holding a ``<title>``, a ``<rect>`` and the node name as text; each
    edge is ``<path class="edge on-path">`` when it leads to a visited node.
    """
    nodes = decision.nodes
    if not nodes:
        return (
            '<svg xmlns="http://www.w3.org/2000/svg" class="tree tree-empty" width="360" height="40" '
            'viewBox="0 0 360 40" role="img"><title>no tree</title>'
            '<text x="8" y="24" font-size="13" fill="#c62828">(no tree: the checks could not run)</text></svg>'
        )
    count = len(nodes)
    parent: list[int | None] = []
    for i, n in enumerate(nodes):
        p = n.parent
        parent.append(p if isinstance(p, int) and 0 <= p < i else None)
    children: list[list[int]] = [[] for _ in nodes]
    for i, p in enumerate(parent):
        if p is not None:
            children[p].append(i)
    depth = [0] * count
    for i, p in enumerate(parent):
        if p is not None:
            depth[i] = depth[p] + 1
    # A node whose children are all leaves keeps them in a column under itself, indented; other
    # children sit side by side in tree order, each parent centred over its children.
    stacked = [bool(children[i]) and all(not children[c] for c in children[i]) for i in range(count)]
    in_stack = [p is not None and stacked[p] for p in parent]
    lines = [textwrap.wrap(n.name or "(unnamed)", WRAP) or [""] for n in nodes]
    max_lines = max(len(ls) for ls in lines)
    box_h = PAD * 2 + (max_lines + 1) * LINE_H
    x = [0.0] * count
    y = [0.0] * count
    cursor = 0.0
    for i in range(count):
        if in_stack[i]:
            continue
        if stacked[i]:
            x[i] = cursor
            for c in children[i]:
                x[c] = cursor + INDENT
            cursor += BOX_W + INDENT + GAP_X
        elif not children[i]:
            x[i] = cursor
            cursor += BOX_W + GAP_X
    for i in reversed(range(count)):
        if children[i] and not stacked[i]:
            x[i] = (x[children[i][0]] + x[children[i][-1]]) / 2
    for i in range(count):
        p = parent[i]
        if in_stack[i] and p is not None:
            y[i] = y[p] + (children[p].index(i) + 1) * (box_h + STACK_GAP)
        else:
            y[i] = depth[i] * (box_h + LEVEL_GAP)
    width = cursor - GAP_X + 2 * MARGIN
    height = max(y) + box_h + 2 * MARGIN

    def top(i: int) -> float:
        return MARGIN + y[i]

    def centre(i: int) -> float:
        return MARGIN + x[i] + BOX_W / 2

    visited = [_visited(n.status) for n in nodes]
    on_path = [visited[i] and (parent[i] is None or visited[parent[i]]) for i in range(count)]
    path_names = " → ".join(n.name for n, v in zip(nodes, visited, strict=True) if v)
    out = [
        f'<svg xmlns="http://www.w3.org/2000/svg" class="tree" width="{width:.0f}" height="{height:.0f}" '
        f'viewBox="0 0 {width:.0f} {height:.0f}" role="img" '
        f'font-family="DejaVu Sans, Verdana, Arial, sans-serif">',
        f"<title>{_E(f'Behaviour tree; path taken: {path_names}')}</title>",
    ]
    edges_off, edges_on = [], []
    for i in range(count):
        p = parent[i]
        if p is None:
            continue
        if in_stack[i]:
            x1, y1 = MARGIN + x[p] + INDENT / 2, top(p) + box_h
            y2 = top(i) + box_h / 2
            d = f"M{x1:.1f},{y1:.1f} V{y2:.1f} H{MARGIN + x[i]:.1f}"
        else:
            x1, y1 = centre(p), top(p) + box_h
            x2, y2 = centre(i), top(i)
            mid = (y1 + y2) / 2
            d = f"M{x1:.1f},{y1:.1f} C{x1:.1f},{mid:.1f} {x2:.1f},{mid:.1f} {x2:.1f},{y2:.1f}"
        if on_path[i]:
            stroke = STATUS_COLOURS[_status(nodes[i].status)][1]
            edges_on.append(
                f'<path class="edge on-path" d="{d}" fill="none" stroke="{stroke}" stroke-width="3"/>'
            )
        else:
            edges_off.append(
                f'<path class="edge off-path" d="{d}" fill="none" stroke="#c4c4c4" '
                f'stroke-width="1.2" stroke-dasharray="4 3"/>'
            )
    out += edges_off + edges_on
    for i, n in enumerate(nodes):
        status = _status(n.status)
        fill, stroke, ink = STATUS_COLOURS[status]
        classes = f"node status-{status.lower()} {'on-path' if on_path[i] else 'off-path'}"
        tip = f"{n.name}\n{n.class_name} ({n.kind}): {STATUS_WORDS[status]}"
        if n.message:
            tip += f"\n{n.message}"
        bx, by = MARGIN + x[i], top(i)
        out.append(f'<g class="{_E(classes)}" data-index="{i}" data-status="{status}">')
        out.append(f"<title>{_E(tip)}</title>")
        out.append(
            f'<rect x="{bx:.1f}" y="{by:.1f}" width="{BOX_W}" height="{box_h}" rx="7" '
            f'fill="{fill}" stroke="{stroke}" stroke-width="{2.5 if on_path[i] else 1}"/>'
        )
        text_top = by + PAD + LINE_H - 3 + (max_lines - len(lines[i])) * LINE_H / 2
        tspans = "".join(
            f'<tspan x="{centre(i):.1f}" y="{text_top + k * LINE_H:.1f}">{_E(line)}</tspan>'
            for k, line in enumerate(lines[i])
        )
        weight = "600" if on_path[i] else "400"
        out.append(
            f'<text class="name" text-anchor="middle" font-size="10.5" font-weight="{weight}" '
            f'fill="{ink}">{tspans}</text>'
        )
        out.append(
            f'<text class="status" x="{centre(i):.1f}" y="{by + box_h - PAD:.1f}" text-anchor="middle" '
            f'font-size="9" letter-spacing="0.5" fill="{stroke}">{STATUS_WORDS[status].upper()}</text>'
        )
        out.append("</g>")
    out.append("</svg>")
    return "\n".join(out)


# --- the zone grid -----------------------------------------------------------------------

PLOT = 250
G_LEFT, G_TOP, G_RIGHT = 52, 14, 14
G_BOTTOM = 44
LEGEND_LINE = 15


def _reading(value: Any) -> float | None:
    try:
        v = float(value)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def _breaks(grid: EmotionGrid, axis: int) -> list[float]:
    """Every bound the grid's rules put on one axis, with the square's edges."""
    prefix = ("valence_", "arousal_")[axis]
    values = {-1.0, 1.0}
    for rule in grid.rules:
        for box in rule.boxes:
            for name, bound in box.bounds:
                if name.startswith(prefix) and -1.0 < bound < 1.0:
                    values.add(float(bound))
    return sorted(values)


def zone_regions(grid: EmotionGrid) -> list[tuple[str, float, float, float, float]]:
    """The grid's zones as rectangles (zone, v0, v1, a0, a1) covering [-1, 1]^2.

    Between consecutive bounds no rule can change its answer, so each such cell is judged at
    its centre by the grid itself (``grid.zone``); cells of one zone are then merged, first
    along valence, then along arousal.
    """
    vs, as_ = _breaks(grid, 0), _breaks(grid, 1)
    rows = []
    for a0, a1 in pairwise(as_):
        am = (a0 + a1) / 2
        segments: list[list[Any]] = []
        for v0, v1 in pairwise(vs):
            zone = grid.zone((v0 + v1) / 2, am)
            if segments and segments[-1][0] == zone:
                segments[-1][2] = v1
            else:
                segments.append([zone, v0, v1])
        rows.append((a0, a1, [tuple(s) for s in segments]))
    rects: list[tuple[str, float, float, float, float]] = []
    open_: dict[tuple, list[float]] = {}
    for a0, a1, segments in rows:
        keys = set(segments)
        for key in list(open_):
            if key not in keys:
                lo, hi = open_.pop(key)
                rects.append((key[0], key[1], key[2], lo, hi))
        for key in segments:
            if key in open_:
                open_[key][1] = a1
            else:
                open_[key] = [a0, a1]
    for key, (lo, hi) in open_.items():
        rects.append((key[0], key[1], key[2], lo, hi))
    return rects


def zone_grid_svg(
    grid: EmotionGrid, valence: float | None, arousal: float | None, *, label: str | None = None
) -> str:
    """The valence-arousal square with each zone's region filled, and the reading marked.

    The reading is ``<g class="reading">`` (a point with its coordinates and zone); an absent
    reading is drawn as ``<g class="reading-absent">`` saying 'no reading'.
    """
    v, a = _reading(valence), _reading(arousal)
    legend_rows = len(grid.rules)
    width = G_LEFT + PLOT + G_RIGHT
    height = G_TOP + PLOT + G_BOTTOM + legend_rows * LEGEND_LINE + 6

    def px(value: float) -> float:
        return G_LEFT + (max(-1.0, min(1.0, value)) + 1) / 2 * PLOT

    def py(value: float) -> float:
        return G_TOP + (1 - (max(-1.0, min(1.0, value)) + 1) / 2) * PLOT

    absent = v is None or a is None
    zone = grid.zone(None if absent else v, None if absent else a)
    caption = (
        f"no reading (treated as the cautious zone {zone})"
        if absent
        else f"reading: valence {v:+.2f}, arousal {a:+.2f} → zone {zone}"
    )
    out = [
        f'<svg xmlns="http://www.w3.org/2000/svg" class="zone-grid" width="{width}" height="{height}" '
        f'viewBox="0 0 {width} {height}" role="img" font-family="DejaVu Sans, Verdana, Arial, sans-serif">',
        f"<title>{_E('Emotion zones; ' + caption)}</title>",
    ]
    rects = zone_regions(grid)
    biggest: dict[str, tuple[float, tuple]] = {}
    for z, v0, v1, a0, a1 in rects:
        x0, x1, y0, y1 = px(v0), px(v1), py(a1), py(a0)
        colour = ZONE_COLOURS.get(z, UNKNOWN_ZONE_COLOUR)
        out.append(
            f'<rect class="zone zone-{_E(z)}" x="{x0:.1f}" y="{y0:.1f}" width="{x1 - x0:.1f}" '
            f'height="{y1 - y0:.1f}" fill="{colour}"><title>{_E(z)}</title></rect>'
        )
        area = (x1 - x0) * (y1 - y0)
        if area > biggest.get(z, (0.0, ()))[0]:
            biggest[z] = (area, (x0, x1, y0, y1))
    for z, (_area, (x0, x1, y0, y1)) in biggest.items():
        if x1 - x0 >= 34 and y1 - y0 >= 14:
            out.append(
                f'<text class="zone-label" x="{(x0 + x1) / 2:.1f}" y="{(y0 + y1) / 2 + 4:.1f}" '
                f'text-anchor="middle" font-size="11" fill="#333" fill-opacity="0.75">{_E(z)}</text>'
            )
    # Axes: the frame, the zero lines, ticks and titles.
    out.append(f'<rect x="{G_LEFT}" y="{G_TOP}" width="{PLOT}" height="{PLOT}" fill="none" stroke="#555"/>')
    out.append(
        f'<line x1="{px(0):.1f}" y1="{G_TOP}" x2="{px(0):.1f}" y2="{G_TOP + PLOT}" stroke="#555" '
        f'stroke-opacity="0.35"/><line x1="{G_LEFT}" y1="{py(0):.1f}" x2="{G_LEFT + PLOT}" '
        f'y2="{py(0):.1f}" stroke="#555" stroke-opacity="0.35"/>'
    )
    for tick in (-1.0, -0.5, 0.0, 0.5, 1.0):
        out.append(
            f'<text class="tick" x="{px(tick):.1f}" y="{G_TOP + PLOT + 13}" text-anchor="middle" '
            f'font-size="9" fill="#444">{tick:g}</text>'
            f'<text class="tick" x="{G_LEFT - 5}" y="{py(tick) + 3:.1f}" text-anchor="end" '
            f'font-size="9" fill="#444">{tick:g}</text>'
        )
    out.append(
        f'<text class="axis-label" x="{G_LEFT + PLOT / 2}" y="{G_TOP + PLOT + 28}" text-anchor="middle" '
        f'font-size="11" fill="#222">valence (unpleasant → pleasant)</text>'
    )
    out.append(
        f'<text class="axis-label" transform="translate({G_LEFT - 30},{G_TOP + PLOT / 2}) rotate(-90)" '
        f'text-anchor="middle" font-size="11" fill="#222">arousal (calm → excited)</text>'
    )
    if absent:
        out.append(
            f'<g class="reading-absent"><title>{_E(caption)}</title>'
            f'<rect x="{px(0) - 62:.1f}" y="{py(0) - 22:.1f}" width="124" height="44" rx="6" '
            f'fill="#fff" fill-opacity="0.9" stroke="#555" stroke-dasharray="4 3"/>'
            f'<text x="{px(0):.1f}" y="{py(0) - 3:.1f}" text-anchor="middle" font-size="13" '
            f'font-weight="600" fill="#222">no reading</text>'
            f'<text x="{px(0):.1f}" y="{py(0) + 13:.1f}" text-anchor="middle" font-size="9" '
            f'fill="#444">cautious zone: {_E(zone)}</text></g>'
        )
    else:
        assert v is not None and a is not None
        cx, cy = px(v), py(a)
        text = f"{label + ' ' if label else ''}({v:+.2f}, {a:+.2f})"
        right = cx < G_LEFT + PLOT * 0.6
        tx = cx + 10 if right else cx - 10
        ty = cy - 9 if cy > G_TOP + 20 else cy + 18
        out.append(
            f'<g class="reading" data-valence="{v:.3f}" data-arousal="{a:.3f}" data-zone="{_E(zone)}">'
            f"<title>{_E(caption)}</title>"
            f'<line x1="{cx:.1f}" y1="{G_TOP}" x2="{cx:.1f}" y2="{G_TOP + PLOT}" stroke="#111" '
            f'stroke-opacity="0.45" stroke-dasharray="3 3"/>'
            f'<line x1="{G_LEFT}" y1="{cy:.1f}" x2="{G_LEFT + PLOT}" y2="{cy:.1f}" stroke="#111" '
            f'stroke-opacity="0.45" stroke-dasharray="3 3"/>'
            f'<circle cx="{cx:.1f}" cy="{cy:.1f}" r="7" fill="#1a1a1a" stroke="#fff" stroke-width="2.5"/>'
            f'<text x="{tx:.1f}" y="{ty:.1f}" text-anchor="{"start" if right else "end"}" font-size="11" '
            f'font-weight="600" fill="#111" stroke="#fff" stroke-width="3" paint-order="stroke">'
            f"{_E(text)}</text></g>"
        )
    y = G_TOP + PLOT + G_BOTTOM
    for i, rule in enumerate(grid.rules):
        colour = ZONE_COLOURS.get(rule.zone, UNKNOWN_ZONE_COLOUR)
        ly = y + i * LEGEND_LINE
        out.append(
            f'<rect x="{G_LEFT - 40}" y="{ly - 9}" width="11" height="11" fill="{colour}" stroke="#555"/>'
            f'<text class="legend" x="{G_LEFT - 24}" y="{ly}" font-size="10" fill="#222">'
            f"{_E(rule.zone)}: {_E(rule.describe())}</text>"
        )
    out.append("</svg>")
    return "\n".join(out)
