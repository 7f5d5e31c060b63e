"""The GLE scenes tests/gle_oracle.py draws with libgle and with glenv.gle (shared with tests/test_gle.py)."""
import math

RAW, ANGLE, CUT, ROUND, CAP = 0x1, 0x2, 0x3, 0x4, 0x10
FACET, EDGE, PATH_EDGE, CLOSED = 0x100, 0x200, 0x400, 0x1000
JOINS = {"raw": RAW, "angle": ANGLE, "cut": CUT, "round": ROUND}

# a bent path with a sharp corner, a gentle one and a repeated (degenerate) point
PATH = [(-9.0, -4.0, 0.0), (-6.0, -3.0, 0.0), (-2.0, 3.0, 1.0), (2.0, 3.0, 1.0), (2.0, 3.0, 1.0),
        (5.0, -2.0, -2.0), (8.0, -1.0, 0.0), (10.0, 0.0, 1.0)]
COLORS = [(1.0, 0.2, 0.2), (0.9, 0.6, 0.1), (0.2, 0.9, 0.3), (0.1, 0.5, 0.9), (0.7, 0.2, 0.9),
          (0.9, 0.9, 0.2), (0.3, 0.9, 0.9), (1.0, 1.0, 1.0)]
# gentler corners for cut joins: at PATH's sharpest corner a cut join's cap loop is not planar,
# and GLU's tessellator and ours then fill it with different triangles (a visible sliver)
PATH_CUT = [(-9.0, -4.0, 0.0), (-6.0, -3.0, 0.0), (-2.0, 1.0, 1.0), (2.0, 2.0, 1.0), (2.0, 2.0, 1.0),
            (6.0, 0.0, -1.0), (8.0, -1.0, 0.0), (10.0, 0.0, 1.0)]
COLORS_CUT = COLORS
RADII = [1.0, 1.5, 2.0, 1.0, 1.2, 2.5, 1.5, 1.0]
CONE_PATH = [(-6.0, 6.0, 0.0), (6.0, 6.0, 0.0), (6.0, -6.0, 0.0), (-6.0, -6.0, 0.0), (-6.0, 6.0, 0.0),
             (6.0, 6.0, 0.0)]
CONE_COLORS = [(0.0, 0.0, 0.0), (0.0, 0.8, 0.3), (0.8, 0.3, 0.0), (0.2, 0.3, 0.9), (0.2, 0.8, 0.5),
               (0.0, 0.0, 0.0)]

# a concave, L-shaped contour with its outward facet normals
L_SHAPE = [(-2.0, -2.0), (2.0, -2.0), (2.0, -0.5), (-0.5, -0.5), (-0.5, 2.0), (-2.0, 2.0)]


def _facet_normals(contour):
    normals = []
    for i in range(len(contour)):
        (x0, y0), (x1, y1) = contour[i], contour[(i + 1) % len(contour)]
        length = math.hypot(x1 - x0, y1 - y0)
        normals.append(((y1 - y0) / length, -(x1 - x0) / length))
    return normals


L_NORMALS = _facet_normals(L_SHAPE)
SQUARE_MID = [(-2.0, -2.0), (0.0, -2.0), (2.0, -2.0), (2.0, 2.0), (-2.0, 2.0)]
SQUARE_MID_NORMALS = _facet_normals(SQUARE_MID)
EXTRUDE_PATH = [(0.0, -9.0, 0.0), (0.0, -6.0, 0.0), (3.0, 0.0, 2.0), (0.0, 6.0, 0.0), (-2.0, 9.0, -1.0),
                (-3.0, 11.0, -2.0)]
XFORMS = [[[1.0 + 0.1 * i, 0.2 * i, 0.3], [-0.1 * i, 1.0, 0.0]] for i in range(len(EXTRUDE_PATH))]
TWISTS = [0.0, 0.0, 30.0, 75.0, 120.0, 120.0]


def _case(name, style, call, *args, **extra):
    return dict(name=name, style=style, call=call, args=list(args), **extra)


def _cases():
    cases = []
    for jname, join in JOINS.items():
        for nname, norm in (("facet", FACET), ("edge", EDGE)):
            for cap in (0, CAP):
                tag = f"{jname}-{nname}" + ("-cap" if cap else "")
                path, colors = (PATH_CUT, COLORS_CUT) if join == CUT else (PATH, COLORS)
                cases.append(_case(f"polycylinder-{tag}", join | norm | cap, "glePolyCylinder", path, colors, 1.2))
                cases.append(_case(f"extrusion-{tag}", join | norm | cap | CLOSED, "gleExtrusion", L_SHAPE,
                                   L_NORMALS, None, EXTRUDE_PATH, None))
        cases.append(_case(f"polycone-{jname}-edge-cap", join | EDGE | CAP, "glePolyCone", PATH, None, RADII))
        cases.append(_case(f"superextrusion-{jname}-edge", join | EDGE | CLOSED, "gleSuperExtrusion", L_SHAPE,
                           L_NORMALS, (0.0, 0.0, 1.0), EXTRUDE_PATH, COLORS[:6], XFORMS))
    cases += [
        _case("polycone-corpus-cone", EDGE | ANGLE | CAP, "glePolyCone", CONE_PATH, CONE_COLORS,
              (1, 1, 3, 0.5, 2, 1)),
        _case("polycone-angle-edge-open", EDGE | ANGLE, "glePolyCone", CONE_PATH, CONE_COLORS,
              (1, 1, 3, 0.5, 2, 1)),
        _case("polycylinder-angle-unlit", ANGLE, "glePolyCylinder", PATH, COLORS, 1.2, lit=False),
        _case("polycylinder-angle-pathedge", ANGLE | PATH_EDGE, "glePolyCylinder", PATH, None, 1.2),
        _case("polycylinder-angle-sides7", ANGLE | EDGE, "glePolyCylinder", PATH, None, 1.2, sides=7),
        _case("extrusion-open-contour", ANGLE | FACET, "gleExtrusion", L_SHAPE, L_NORMALS, (1.0, 0.0, 0.0),
              EXTRUDE_PATH, COLORS[:6]),
        _case("twistextrusion-angle", ANGLE | FACET | CLOSED, "gleTwistExtrusion", L_SHAPE, L_NORMALS, None,
              EXTRUDE_PATH, None, TWISTS),
        _case("helicoid-corpus-helix", EDGE | ANGLE | CAP, "gleHelicoid", 1.0, 6.0, 2.0, -3.0, 4.0, None, None,
              0.0, 1080.0),
        _case("helicoid-open", EDGE | ANGLE, "gleHelicoid", 1.0, 6.0, 2.0, -3.0, 4.0, None, None, 0.0, 720.0),
        _case("toroid", EDGE | ANGLE, "gleToroid", 1.5, 7.0, 1.0, -2.0, 3.0, None, None, 10.0, 500.0),
        _case("spiral-xform", FACET | ANGLE | CLOSED, "gleSpiral", L_SHAPE, L_NORMALS, (0.0, 0.0, 1.0), 6.0, 1.0,
              -4.0, 3.0, [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[0.2, 0.1, 0.5], [0.0, -0.2, 0.0]], 0.0, 400.0),
        _case("lathe", EDGE | ANGLE | CLOSED, "gleLathe", L_SHAPE, L_NORMALS, (0.0, 0.0, 1.0), 6.0, 1.0, -4.0, 3.0,
              None, None, 0.0, 360.0),
        # a contour with a point in the middle of an edge: GLE's caps skip collinear points
        _case("extrusion-collinear-cap", ANGLE | FACET | CAP | CLOSED, "gleExtrusion", SQUARE_MID, SQUARE_MID_NORMALS,
              None, EXTRUDE_PATH, None),
        _case("screw", FACET | ANGLE | CLOSED | CAP, "gleScrew", L_SHAPE, L_NORMALS, (0.0, 1.0, 0.0), -8.0, 8.0,
              200.0),
        _case("screw-open", FACET | ANGLE | CLOSED, "gleScrew", L_SHAPE, L_NORMALS, (0.0, 1.0, 0.0), -8.0, 8.0,
              200.0),
    ]
    for mode, tname in ((1, "vertex-flat"), (2, "normal-flat"), (3, "vertex-cyl"), (4, "normal-cyl"),
                        (5, "vertex-sph"), (6, "normal-sph"), (7, "vertex-model-flat"), (9, "vertex-model-cyl"),
                        (10, "normal-model-cyl"), (11, "vertex-model-sph")):
        cases.append(_case(f"texture-{tname}", ANGLE | EDGE, "glePolyCylinder", PATH, None, 1.2,
                           texture=0x10000 | mode, textured=True))
    return cases


CASES = _cases()
