"""Tessellator cases, run the same way through real libGLU and through glenv.glu.tess.

Imported by tests/test_glu_tess.py (which runs the cases on glenv's port) and run as a
script in its own process, where it runs them on PyOpenGL's GLU (libGLU) and prints
one JSON object: case name -> the list of callback events.  The tessellator needs no GL
context, only libGLU; two GL libraries never meet in one process.

An event is [kind, ...]: ["begin", type], ["vertex", label], ["end"], ["edge", flag],
["error", code], ["combine", coords, in_labels, weights, out_label], plus the polygon
data for the _DATA forms.  Floats go through JSON as repr, so the comparison is exact.
"""
import json
import math
import random
import sys

NO_ORACLE = 77

# GLU enums, spelled out so this module imports nothing GL
ODD, NONZERO, POSITIVE, NEGATIVE, ABS_GEQ_TWO = 100130, 100131, 100132, 100133, 100134
WINDING_RULES = (ODD, NONZERO, POSITIVE, NEGATIVE, ABS_GEQ_TWO)
GLU_TESS_BEGIN, GLU_TESS_VERTEX, GLU_TESS_END, GLU_TESS_ERROR = 100100, 100101, 100102, 100103
GLU_TESS_EDGE_FLAG, GLU_TESS_COMBINE = 100104, 100105
GLU_TESS_BEGIN_DATA, GLU_TESS_VERTEX_DATA, GLU_TESS_END_DATA = 100106, 100107, 100108
GLU_TESS_ERROR_DATA, GLU_TESS_EDGE_FLAG_DATA, GLU_TESS_COMBINE_DATA = 100109, 100110, 100111
GLU_TESS_WINDING_RULE, GLU_TESS_BOUNDARY_ONLY, GLU_TESS_TOLERANCE = 100140, 100141, 100142


def _star(n, k, r=1.0, z=0.0, phase=0.3):
    return [(r * math.cos(phase + 2 * math.pi * i * k / n), r * math.sin(phase + 2 * math.pi * i * k / n), z)
            for i in range(n)]


def _square(cx, cy, h, reverse=False):
    pts = [(cx - h, cy - h, 0.0), (cx + h, cy - h, 0.0), (cx + h, cy + h, 0.0), (cx - h, cy + h, 0.0)]
    return pts[::-1] if reverse else pts


def _random_polygon(seed, n, grid=None):
    rng = random.Random(seed)
    if grid:  # integer grid points: many collinear and coincident features
        return [(float(rng.randint(-grid, grid)), float(rng.randint(-grid, grid)), 0.0) for _ in range(n)]
    return [(rng.uniform(-1, 1), rng.uniform(-1, 1), 0.0) for _ in range(n)]


def _cases():
    c = {}
    concave = [(0, 0, 0), (4, 0, 0), (4, 3, 0), (2, 1, 0), (0, 3, 0)]
    arrow = [(0, 1, 0), (3, 1, 0), (3, 0, 0), (5, 2, 0), (3, 4, 0), (3, 3, 0), (0, 3, 0)]
    c["convex_quad_ccw"] = dict(contours=[_square(0, 0, 1)])
    c["convex_quad_cw"] = dict(contours=[_square(0, 0, 1, reverse=True)])
    c["triangle"] = dict(contours=[[(0, 0, 0), (1, 0, 0), (0, 1, 0)]])
    c["hexagon"] = dict(contours=[_star(6, 1)])
    c["concave"] = dict(contours=[concave])
    c["arrow"] = dict(contours=[arrow])
    c["arrow_3d_xz"] = dict(contours=[[(x, 0.5 * x, y) for x, y, _ in arrow]])
    c["square_hole"] = dict(contours=[_square(0, 0, 2), _square(0, 0, 1)])
    c["square_hole_reversed"] = dict(contours=[_square(0, 0, 2), _square(0, 0, 1, reverse=True)])
    c["two_holes"] = dict(contours=[_square(0, 0, 3), _square(-1.5, 0, 1), _square(1.5, 0.5, 0.8)])
    for rule in WINDING_RULES:
        c[f"star5_{rule}"] = dict(contours=[_star(5, 2)], winding=rule, combine=True)
        c[f"overlap_{rule}"] = dict(contours=[_square(0, 0, 1), _square(0.7, 0.6, 1), _square(0.2, 0.9, 0.8, True)],
                                    winding=rule, combine=True)
        c[f"star7_{rule}"] = dict(contours=[_star(7, 3)], winding=rule, combine=True)
    c["star5_no_combine"] = dict(contours=[_star(5, 2)], combine=False)
    c["star5_boundary"] = dict(contours=[_star(5, 2)], winding=NONZERO, boundary=True, combine=True)
    c["hole_boundary"] = dict(contours=[_square(0, 0, 2), _square(0, 0, 1)], boundary=True)
    c["quad_boundary"] = dict(contours=[_square(0, 0, 1)], boundary=True)
    c["concave_edge_flags"] = dict(contours=[concave], edge=True)
    c["hole_edge_flags"] = dict(contours=[_square(0, 0, 2), _square(0, 0, 1)], edge=True)
    c["quad_edge_flags"] = dict(contours=[_square(0, 0, 1)], edge=True)
    c["normal_down"] = dict(contours=[arrow], normal=(0, 0, -1))
    c["normal_up_cw_quad"] = dict(contours=[_square(0, 0, 1, reverse=True)], normal=(0, 0, 1))
    c["normal_up_positive_cw"] = dict(contours=[_square(0, 0, 1, reverse=True)], normal=(0, 0, 1), winding=POSITIVE)
    c["duplicate_vertices"] = dict(contours=[[(0, 0, 0), (2, 0, 0), (2, 0, 0), (2, 2, 0), (1, 1, 0), (0, 2, 0)]],
                                   combine=True)
    c["shared_vertex"] = dict(contours=[[(0, 0, 0), (1, 0, 0), (1, 1, 0)], [(1, 1, 0), (2, 1, 0), (2, 2, 0)]],
                              combine=True)
    c["collinear"] = dict(contours=[[(0, 0, 0), (1, 0, 0), (2, 0, 0), (2, 1, 0), (0, 1, 0)]])
    c["degenerate_line"] = dict(contours=[[(0, 0, 0), (1, 1, 0), (2, 2, 0)]])
    c["two_vertices"] = dict(contours=[[(0, 0, 0), (1, 1, 0)]])
    c["empty"] = dict(contours=[])
    c["big_circle"] = dict(contours=[_star(150, 1)])  # beyond the 100-vertex cache
    c["data_forms"] = dict(contours=[_star(5, 2)], winding=NONZERO, combine=True, data=True, edge=True)
    c["data_forms_fan"] = dict(contours=[_square(0, 0, 1)], data=True)
    c["legacy"] = dict(contours=[_square(0, 0, 2), _square(0, 0, 1)], legacy=True)
    c["legacy_data"] = dict(contours=[concave], legacy=True, data=True)
    for i in range(8):
        c[f"random_{i}"] = dict(contours=[_random_polygon(i, 9 + 3 * i)], winding=WINDING_RULES[i % 5],
                                combine=True)
    for i in range(4):
        c[f"grid_{i}"] = dict(contours=[_random_polygon(100 + i, 12, grid=3), _random_polygon(200 + i, 6, grid=3)],
                              winding=WINDING_RULES[(i + 1) % 5], combine=True)
    c["errors"] = dict(script="errors")
    return c


CASES = _cases()


def run_case(glu, case):
    """Run one case through the module `glu` (OpenGL.GLU or glenv.glu); return the events."""
    events = []
    if case.get("script") == "errors":
        return _run_errors(glu, events)
    use_data = case.get("data", False)
    poly = "POLY" if use_data else None
    tess = glu.gluNewTess()
    counter = [0]

    def combine(coords, vertex_data, weight, *polygon):
        counter[0] += 1
        label = f"c{counter[0]}"
        events.append(["combine", [float(x) for x in coords], list(vertex_data),
                       [float(w) for w in weight], label] + list(polygon))
        return label

    if use_data:
        glu.gluTessCallback(tess, GLU_TESS_BEGIN_DATA, lambda t, d: events.append(["begin", int(t), d]))
        glu.gluTessCallback(tess, GLU_TESS_VERTEX_DATA, lambda v, *d: events.append(["vertex", v] + list(d)))
        glu.gluTessCallback(tess, GLU_TESS_END_DATA, lambda d: events.append(["end", d]))
        glu.gluTessCallback(tess, GLU_TESS_ERROR_DATA, lambda e, d: events.append(["error", int(e), d]))
        if case.get("edge"):
            glu.gluTessCallback(tess, GLU_TESS_EDGE_FLAG_DATA, lambda f, d: events.append(["edge", int(f), d]))
        if case.get("combine"):
            glu.gluTessCallback(tess, GLU_TESS_COMBINE_DATA, combine)
    else:
        glu.gluTessCallback(tess, GLU_TESS_BEGIN, lambda t: events.append(["begin", int(t)]))
        glu.gluTessCallback(tess, GLU_TESS_VERTEX, lambda v: events.append(["vertex", v]))
        glu.gluTessCallback(tess, GLU_TESS_END, lambda: events.append(["end"]))
        glu.gluTessCallback(tess, GLU_TESS_ERROR, lambda e: events.append(["error", int(e)]))
        if case.get("edge"):
            glu.gluTessCallback(tess, GLU_TESS_EDGE_FLAG, lambda f: events.append(["edge", int(f)]))
        if case.get("combine"):
            glu.gluTessCallback(tess, GLU_TESS_COMBINE, combine)
    glu.gluTessProperty(tess, GLU_TESS_WINDING_RULE, case.get("winding", ODD))
    glu.gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, 1 if case.get("boundary") else 0)
    if "normal" in case:
        glu.gluTessNormal(tess, *case["normal"])
    contours = case["contours"]
    if case.get("legacy"):
        glu.gluBeginPolygon(tess)
        for k, contour in enumerate(contours):
            if k:
                glu.gluNextContour(tess, 100125)  # GLU_INTERIOR, ignored
            for i, p in enumerate(contour):
                glu.gluTessVertex(tess, [float(x) for x in p], f"v{k}.{i}")
        glu.gluEndPolygon(tess)
    else:
        glu.gluTessBeginPolygon(tess, poly)
        for k, contour in enumerate(contours):
            glu.gluTessBeginContour(tess)
            for i, p in enumerate(contour):
                glu.gluTessVertex(tess, [float(x) for x in p], f"v{k}.{i}")
            glu.gluTessEndContour(tess)
        glu.gluTessEndPolygon(tess)
    glu.gluDeleteTess(tess)
    return events


def _run_errors(glu, events):
    tess = glu.gluNewTess()
    glu.gluTessCallback(tess, GLU_TESS_ERROR, lambda e: events.append(["error", int(e)]))
    glu.gluTessCallback(tess, GLU_TESS_BEGIN, lambda t: events.append(["begin", int(t)]))
    glu.gluTessCallback(tess, GLU_TESS_VERTEX, lambda v: events.append(["vertex", v]))
    glu.gluTessCallback(tess, GLU_TESS_END, lambda: events.append(["end"]))
    for which, value in ((GLU_TESS_TOLERANCE, 2.0), (GLU_TESS_TOLERANCE, 0.25), (GLU_TESS_WINDING_RULE, 1.5),
                         (GLU_TESS_WINDING_RULE, -1.0), (GLU_TESS_WINDING_RULE, NEGATIVE), (12345, 1.0)):
        glu.gluTessProperty(tess, which, value)
        events.append(["props"] + [float(glu.gluGetTessProperty(tess, w)) for w in
                                   (GLU_TESS_TOLERANCE, GLU_TESS_WINDING_RULE, GLU_TESS_BOUNDARY_ONLY)])
    # libGLU quietly treats an unknown integer winding rule as GLU_TESS_BOUNDARY_ONLY
    glu.gluTessProperty(tess, GLU_TESS_WINDING_RULE, 7.0)
    events.append(["props", float(glu.gluGetTessProperty(tess, GLU_TESS_BOUNDARY_ONLY))])
    glu.gluTessProperty(tess, GLU_TESS_BOUNDARY_ONLY, 0)
    glu.gluTessProperty(tess, GLU_TESS_WINDING_RULE, ODD)
    events.append(["props", float(glu.gluGetTessProperty(tess, 4242))])
    # a vertex without gluTessBeginPolygon/Contour; an end polygon inside a contour
    glu.gluTessVertex(tess, [0.0, 0.0, 0.0], "a")
    glu.gluTessVertex(tess, [1.0, 0.0, 0.0], "b")
    glu.gluTessVertex(tess, [0.0, 1.0, 0.0], "c")
    glu.gluTessEndPolygon(tess)
    # a coordinate beyond GLU_TESS_MAX_COORD is clamped, with an error
    glu.gluTessBeginPolygon(tess, None)
    glu.gluTessBeginContour(tess)
    for i, p in enumerate(((0.0, 0.0, 0.0), (1e151, 0.0, 0.0), (0.0, 1.0, 0.0))):
        glu.gluTessVertex(tess, p, f"big{i}")
    glu.gluTessEndContour(tess)
    glu.gluTessEndPolygon(tess)
    # a new polygon while one is open: missing end contour and end polygon
    glu.gluTessBeginPolygon(tess, None)
    glu.gluTessBeginContour(tess)
    glu.gluTessVertex(tess, [0.0, 0.0, 0.0], "x")
    glu.gluTessBeginPolygon(tess, None)
    glu.gluTessEndPolygon(tess)
    glu.gluDeleteTess(tess)
    return events


def main():
    try:
        from OpenGL import GLU
    except Exception as exc:  # PyOpenGL or libGLU missing: nothing to compare against
        print(f"PyOpenGL GLU unavailable: {exc}", file=sys.stderr)
        sys.exit(NO_ORACLE)
    out = {name: run_case(GLU, case) for name, case in CASES.items()}
    json.dump(out, sys.stdout)


if __name__ == "__main__":
    main()
