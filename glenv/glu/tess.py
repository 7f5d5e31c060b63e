"""The GLU polygon tessellator: a port of SGI libGLU's libtess (Eric Veach, 1994).

The sweep-line algorithm, the half-edge mesh, the priority queue (with its seeded
quicksort), the edge dictionary, the monotone tessellation and the fan/strip grouping
are ported function by function from libGLU 9.0's ``src/libtess`` (mesh.c, sweep.c,
geom.c, dict.c, priorityq.c, priorityq-heap.c, normal.c, tessmono.c, render.c, tess.c),
so the callbacks see the same primitives, in the same order, with the same vertices and
the same combine calls as a program on the real libGLU.  tests/test_glu_tess.py checks
that against libGLU itself.

The callbacks follow PyOpenGL's calling convention (OpenGL/GLU/tess.py): the vertex
callback gets the object passed to gluTessVertex, combine gets (coords, vertex_data,
weight[, polygon_data]) and returns the new vertex's data, the _DATA forms get the
object passed to gluTessBeginPolygon last.

Original code: SGI Free Software License B (Version 2.0, Sept. 18, 2008)
Copyright (C) 1991-2000 Silicon Graphics, Inc. All Rights Reserved.

Permission is hereby granted, free of charge, to any person obtaining a copy of this
software and associated documentation files (the "Software"), to deal in the Software
without restriction, including without limitation the rights to use, copy, modify,
merge, publish, distribute, sublicense, and/or sell copies of the Software, and to permit
persons to whom the Software is furnished to do so, subject to the following conditions:

The above copyright notice including the dates of first publication and either this
permission notice or a reference to http://oss.sgi.com/projects/FreeB/ shall be included
in all copies or substantial portions of the Software.

THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR IMPLIED,
INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY, FITNESS FOR A PARTICULAR
PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL SILICON GRAPHICS, INC. BE LIABLE FOR ANY
CLAIM, DAMAGES OR OTHER LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE,
ARISING FROM, OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN
THE SOFTWARE.

Except as contained in this notice, the name of Silicon Graphics, Inc. shall not be used
in advertising or otherwise to promote the sale, use or other dealings in this Software
without prior written authorization from Silicon Graphics, Inc.
"""
import numpy as _np

from .. import enums as _e

__all__ = [
    "GLUtesselator", "GLUtessellator", "gluNewTess", "gluDeleteTess", "gluTessProperty",
    "gluGetTessProperty", "gluTessNormal", "gluTessCallback", "gluTessBeginPolygon",
    "gluTessEndPolygon", "gluTessBeginContour", "gluTessEndContour", "gluTessVertex",
    "gluBeginPolygon", "gluNextContour", "gluEndPolygon",
]

GLU_TESS_MAX_COORD = 1.0e150
_SENTINEL_COORD = 4 * GLU_TESS_MAX_COORD
_TESS_MAX_CACHE = 100
_ULONG = (1 << 64) - 1  # the quicksort's seed is a C unsigned long (64 bits on Linux)

# A C NULL vertex-data pointer (the merge weights' unused slots, an unset combine result).
# Python's None is a real value here: PyOpenGL passes None as a non-NULL object handle.
_NULL = object()

_T_DORMANT, _T_IN_POLYGON, _T_IN_CONTOUR = 0, 1, 2


# ---------------------------------------------------------------------------------------
# mesh.h / mesh.c: the half-edge mesh


class _Vertex:
    __slots__ = ("next", "prev", "anEdge", "data", "coords", "s", "t", "pqHandle")

    def __init__(self):
        self.next = self.prev = self.anEdge = None
        self.data = _NULL
        self.coords = [0.0, 0.0, 0.0]
        self.s = self.t = 0.0
        self.pqHandle = 0


class _Face:
    __slots__ = ("next", "prev", "anEdge", "trail", "marked", "inside")

    def __init__(self):
        self.next = self.prev = self.anEdge = self.trail = None
        self.marked = self.inside = False


class _HalfEdge:
    # `first` is the half allocated first in C's EdgePair (the lower address); the global
    # edge list links first halves, and MakeEdge/KillEdge pick it with `Sym < e`.
    __slots__ = ("next", "Sym", "Onext", "Lnext", "Org", "Lface", "activeRegion", "winding",
                 "first")

    def __init__(self, first):
        self.next = self.Sym = self.Onext = self.Lnext = self.Org = self.Lface = None
        self.activeRegion = None
        self.winding = 0
        self.first = first

    # mesh.h's derived fields
    @property
    def Rface(self):
        return self.Sym.Lface

    @Rface.setter
    def Rface(self, f):
        self.Sym.Lface = f

    @property
    def Dst(self):
        return self.Sym.Org

    @Dst.setter
    def Dst(self, v):
        self.Sym.Org = v

    @property
    def Oprev(self):
        return self.Sym.Lnext

    @property
    def Lprev(self):
        return self.Onext.Sym

    @property
    def Dprev(self):
        return self.Lnext.Sym

    @property
    def Rprev(self):
        return self.Sym.Onext

    @property
    def Dnext(self):
        return self.Sym.Onext.Sym


class _Mesh:
    __slots__ = ("vHead", "fHead", "eHead", "eHeadSym")

    def __init__(self):
        v = self.vHead = _Vertex()
        f = self.fHead = _Face()
        e = self.eHead = _HalfEdge(True)
        eSym = self.eHeadSym = _HalfEdge(False)
        v.next = v.prev = v
        f.next = f.prev = f
        e.next = e
        e.Sym = eSym
        eSym.next = eSym
        eSym.Sym = e


def _make_edge(eNext):
    e = _HalfEdge(True)
    eSym = _HalfEdge(False)
    if not eNext.first:
        eNext = eNext.Sym
    ePrev = eNext.Sym.next
    eSym.next = ePrev
    ePrev.Sym.next = e
    e.next = eNext
    eNext.Sym.next = eSym
    e.Sym = eSym
    e.Onext = e
    e.Lnext = eSym
    eSym.Sym = e
    eSym.Onext = eSym
    eSym.Lnext = e
    return e


def _splice(a, b):
    aOnext = a.Onext
    bOnext = b.Onext
    aOnext.Sym.Lnext = b
    bOnext.Sym.Lnext = a
    a.Onext = bOnext
    b.Onext = aOnext


def _make_vertex(vNew, eOrig, vNext):
    vPrev = vNext.prev
    vNew.prev = vPrev
    vPrev.next = vNew
    vNew.next = vNext
    vNext.prev = vNew
    vNew.anEdge = eOrig
    vNew.data = _NULL
    e = eOrig
    while True:
        e.Org = vNew
        e = e.Onext
        if e is eOrig:
            break


def _make_face(fNew, eOrig, fNext):
    fPrev = fNext.prev
    fNew.prev = fPrev
    fPrev.next = fNew
    fNew.next = fNext
    fNext.prev = fNew
    fNew.anEdge = eOrig
    fNew.trail = None
    fNew.marked = False
    fNew.inside = fNext.inside  # a split face keeps its "inside" flag
    e = eOrig
    while True:
        e.Lface = fNew
        e = e.Lnext
        if e is eOrig:
            break


def _kill_edge(eDel):
    if not eDel.first:
        eDel = eDel.Sym
    eNext = eDel.next
    ePrev = eDel.Sym.next
    eNext.Sym.next = ePrev
    ePrev.Sym.next = eNext


def _kill_vertex(vDel, newOrg):
    eStart = vDel.anEdge
    e = eStart
    while True:
        e.Org = newOrg
        e = e.Onext
        if e is eStart:
            break
    vPrev = vDel.prev
    vNext = vDel.next
    vNext.prev = vPrev
    vPrev.next = vNext


def _kill_face(fDel, newLface):
    eStart = fDel.anEdge
    e = eStart
    while True:
        e.Lface = newLface
        e = e.Lnext
        if e is eStart:
            break
    fPrev = fDel.prev
    fNext = fDel.next
    fNext.prev = fPrev
    fPrev.next = fNext


def _mesh_make_edge(mesh):
    e = _make_edge(mesh.eHead)
    _make_vertex(_Vertex(), e, mesh.vHead)
    _make_vertex(_Vertex(), e.Sym, mesh.vHead)
    _make_face(_Face(), e, mesh.fHead)
    return e


def _mesh_splice(eOrg, eDst):
    if eOrg is eDst:
        return
    joiningVertices = joiningLoops = False
    if eDst.Org is not eOrg.Org:
        joiningVertices = True
        _kill_vertex(eDst.Org, eOrg.Org)
    if eDst.Lface is not eOrg.Lface:
        joiningLoops = True
        _kill_face(eDst.Lface, eOrg.Lface)
    _splice(eDst, eOrg)
    if not joiningVertices:
        _make_vertex(_Vertex(), eDst, eOrg.Org)
        eOrg.Org.anEdge = eOrg
    if not joiningLoops:
        _make_face(_Face(), eDst, eOrg.Lface)
        eOrg.Lface.anEdge = eOrg


def _mesh_delete(eDel):
    eDelSym = eDel.Sym
    joiningLoops = False
    if eDel.Lface is not eDel.Rface:
        joiningLoops = True
        _kill_face(eDel.Lface, eDel.Rface)
    if eDel.Onext is eDel:
        _kill_vertex(eDel.Org, None)
    else:
        eDel.Rface.anEdge = eDel.Oprev
        eDel.Org.anEdge = eDel.Onext
        _splice(eDel, eDel.Oprev)
        if not joiningLoops:
            _make_face(_Face(), eDel, eDel.Lface)
    if eDelSym.Onext is eDelSym:
        _kill_vertex(eDelSym.Org, None)
        _kill_face(eDelSym.Lface, None)
    else:
        eDel.Lface.anEdge = eDelSym.Oprev
        eDelSym.Org.anEdge = eDelSym.Onext
        _splice(eDelSym, eDelSym.Oprev)
    _kill_edge(eDel)


def _mesh_add_edge_vertex(eOrg):
    eNew = _make_edge(eOrg)
    eNewSym = eNew.Sym
    _splice(eNew, eOrg.Lnext)
    eNew.Org = eOrg.Dst
    _make_vertex(_Vertex(), eNewSym, eNew.Org)
    eNew.Lface = eNewSym.Lface = eOrg.Lface
    return eNew


def _mesh_split_edge(eOrg):
    eNew = _mesh_add_edge_vertex(eOrg).Sym
    _splice(eOrg.Sym, eOrg.Sym.Oprev)
    _splice(eOrg.Sym, eNew)
    eOrg.Dst = eNew.Org
    eNew.Dst.anEdge = eNew.Sym
    eNew.Rface = eOrg.Rface
    eNew.winding = eOrg.winding
    eNew.Sym.winding = eOrg.Sym.winding
    return eNew


def _mesh_connect(eOrg, eDst):
    joiningLoops = False
    eNew = _make_edge(eOrg)
    eNewSym = eNew.Sym
    if eDst.Lface is not eOrg.Lface:
        joiningLoops = True
        _kill_face(eDst.Lface, eOrg.Lface)
    _splice(eNew, eOrg.Lnext)
    _splice(eNewSym, eDst)
    eNew.Org = eOrg.Dst
    eNewSym.Org = eDst.Org
    eNew.Lface = eNewSym.Lface = eOrg.Lface
    eOrg.Lface.anEdge = eNewSym
    if not joiningLoops:
        _make_face(_Face(), eNew, eOrg.Lface)
    return eNew


# ---------------------------------------------------------------------------------------
# geom.h / geom.c


def _vert_eq(u, v):
    return u.s == v.s and u.t == v.t


def _vert_leq(u, v):
    return u.s < v.s or (u.s == v.s and u.t <= v.t)


def _trans_leq(u, v):
    return u.t < v.t or (u.t == v.t and u.s <= v.s)


def _edge_goes_left(e):
    return _vert_leq(e.Dst, e.Org)


def _edge_goes_right(e):
    return _vert_leq(e.Org, e.Dst)


def _vert_l1dist(u, v):
    return abs(u.s - v.s) + abs(u.t - v.t)


def _edge_eval(u, v, w):
    gapL = v.s - u.s
    gapR = w.s - v.s
    if gapL + gapR > 0:
        if gapL < gapR:
            return (v.t - u.t) + (u.t - w.t) * (gapL / (gapL + gapR))
        return (v.t - w.t) + (w.t - u.t) * (gapR / (gapL + gapR))
    return 0.0


def _edge_sign(u, v, w):
    gapL = v.s - u.s
    gapR = w.s - v.s
    if gapL + gapR > 0:
        return (v.t - w.t) * gapL + (v.t - u.t) * gapR
    return 0.0


def _trans_eval(u, v, w):
    gapL = v.t - u.t
    gapR = w.t - v.t
    if gapL + gapR > 0:
        if gapL < gapR:
            return (v.s - u.s) + (u.s - w.s) * (gapL / (gapL + gapR))
        return (v.s - w.s) + (w.s - u.s) * (gapR / (gapL + gapR))
    return 0.0


def _trans_sign(u, v, w):
    gapL = v.t - u.t
    gapR = w.t - v.t
    if gapL + gapR > 0:
        return (v.s - w.s) * gapL + (v.s - u.s) * gapR
    return 0.0


def _interpolate(a, x, b, y):
    a = 0 if a < 0 else a
    b = 0 if b < 0 else b
    if a <= b:
        if b == 0:
            return (x + y) / 2
        return x + (y - x) * (a / (a + b))
    return y + (x - y) * (b / (a + b))


def _edge_intersect(o1, d1, o2, d2, v):
    if not _vert_leq(o1, d1):
        o1, d1 = d1, o1
    if not _vert_leq(o2, d2):
        o2, d2 = d2, o2
    if not _vert_leq(o1, o2):
        o1, o2 = o2, o1
        d1, d2 = d2, d1
    if not _vert_leq(o2, d1):
        v.s = (o2.s + d1.s) / 2
    elif _vert_leq(d1, d2):
        z1 = _edge_eval(o1, o2, d1)
        z2 = _edge_eval(o2, d1, d2)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        v.s = _interpolate(z1, o2.s, z2, d1.s)
    else:
        z1 = _edge_sign(o1, o2, d1)
        z2 = -_edge_sign(o1, d2, d1)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        v.s = _interpolate(z1, o2.s, z2, d2.s)

    if not _trans_leq(o1, d1):
        o1, d1 = d1, o1
    if not _trans_leq(o2, d2):
        o2, d2 = d2, o2
    if not _trans_leq(o1, o2):
        o1, o2 = o2, o1
        d1, d2 = d2, d1
    if not _trans_leq(o2, d1):
        v.t = (o2.t + d1.t) / 2
    elif _trans_leq(d1, d2):
        z1 = _trans_eval(o1, o2, d1)
        z2 = _trans_eval(o2, d1, d2)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        v.t = _interpolate(z1, o2.t, z2, d1.t)
    else:
        z1 = _trans_sign(o1, o2, d1)
        z2 = -_trans_sign(o1, d2, d1)
        if z1 + z2 < 0:
            z1, z2 = -z1, -z2
        v.t = _interpolate(z1, o2.t, z2, d2.t)


# ---------------------------------------------------------------------------------------
# priorityq-heap.c and priorityq.c: a heap plus a sorted array, keys are vertices


class _PQHeap:
    def __init__(self):
        self.size = 0
        self.nodes = [0, 1]  # nodes[i]: handle; nodes[1] = 1 so that minimum() is None
        self.keys = [None, None]  # handles[h].key
        self.where = [0, 0]  # handles[h].node
        self.initialized = False
        self.freeList = 0

    def _grow(self, n):
        while len(self.nodes) <= n:
            self.nodes.append(0)
            self.keys.append(None)
            self.where.append(0)

    def _float_down(self, curr):
        n, h, k = self.nodes, self.where, self.keys
        hCurr = n[curr]
        while True:
            child = curr << 1
            if child < self.size and _vert_leq(k[n[child + 1]], k[n[child]]):
                child += 1
            hChild = n[child] if child < len(n) else 0
            if child > self.size or _vert_leq(k[hCurr], k[hChild]):
                n[curr] = hCurr
                h[hCurr] = curr
                break
            n[curr] = hChild
            h[hChild] = curr
            curr = child

    def _float_up(self, curr):
        n, h, k = self.nodes, self.where, self.keys
        hCurr = n[curr]
        while True:
            parent = curr >> 1
            hParent = n[parent]
            if parent == 0 or _vert_leq(k[hParent], k[hCurr]):
                n[curr] = hCurr
                h[hCurr] = curr
                break
            n[curr] = hParent
            h[hParent] = curr
            curr = parent

    def init(self):
        for i in range(self.size, 0, -1):
            self._float_down(i)
        self.initialized = True

    def insert(self, keyNew):
        self.size += 1
        curr = self.size
        self._grow(curr + 1)
        if self.freeList == 0:
            free = curr
        else:
            free = self.freeList
            self.freeList = self.where[free]
        self.nodes[curr] = free
        self.where[free] = curr
        self.keys[free] = keyNew
        if self.initialized:
            self._float_up(curr)
        return free

    def is_empty(self):
        return self.size == 0

    def minimum(self):
        return self.keys[self.nodes[1]]

    def extract_min(self):
        n, h = self.nodes, self.where
        hMin = n[1]
        mn = self.keys[hMin]
        if self.size > 0:
            n[1] = n[self.size]
            h[n[1]] = 1
            self.keys[hMin] = None
            h[hMin] = self.freeList
            self.freeList = hMin
            self.size -= 1
            if self.size > 0:
                self._float_down(1)
        return mn

    def delete(self, hCurr):
        n, h, k = self.nodes, self.where, self.keys
        curr = h[hCurr]
        n[curr] = n[self.size]
        h[n[curr]] = curr
        self.size -= 1
        if curr <= self.size:
            if curr <= 1 or _vert_leq(k[n[curr >> 1]], k[n[curr]]):
                self._float_down(curr)
            else:
                self._float_up(curr)
        k[hCurr] = None
        h[hCurr] = self.freeList
        self.freeList = hCurr


class _PQ:
    """priorityq.c: vertices inserted before init() are sorted once; later ones go to a heap."""

    def __init__(self):
        self.heap = _PQHeap()
        self.keys = []
        self.order = []
        self.size = 0
        self.initialized = False

    def insert(self, keyNew):
        if self.initialized:
            return self.heap.insert(keyNew)
        curr = self.size
        self.size += 1
        self.keys.append(keyNew)
        return -(curr + 1)  # negative handles index the sorted array

    def init(self):
        keys = self.keys
        order = list(range(self.size))

        def gt(a, b):
            return not _vert_leq(keys[a], keys[b])

        def lt(a, b):
            return not _vert_leq(keys[b], keys[a])

        # Sort the indirect pointers in descending order, with libGLU's seeded quicksort
        # (equal keys must end up in the same order as there).
        stack = [(0, self.size - 1)]
        seed = 2016473283
        while stack:
            p, r = stack.pop()
            while r > p + 10:
                seed = (seed * 1539415821 + 1) & _ULONG
                i = p + seed % (r - p + 1)
                piv = order[i]
                order[i] = order[p]
                order[p] = piv
                i = p - 1
                j = r + 1
                while True:
                    i += 1
                    while gt(order[i], piv):
                        i += 1
                    j -= 1
                    while lt(order[j], piv):
                        j -= 1
                    order[i], order[j] = order[j], order[i]
                    if not i < j:
                        break
                order[i], order[j] = order[j], order[i]  # undo the last swap
                if i - p < r - j:
                    stack.append((j + 1, r))
                    r = i - 1
                else:
                    stack.append((p, i - 1))
                    p = j + 1
            for i in range(p + 1, r + 1):  # insertion sort for small lists
                piv = order[i]
                j = i
                while j > p and lt(order[j - 1], piv):
                    order[j] = order[j - 1]
                    j -= 1
                order[j] = piv
        self.order = order
        self.initialized = True
        self.heap.init()

    def _sort_min(self):
        return self.keys[self.order[self.size - 1]]

    def extract_min(self):
        if self.size == 0:
            return self.heap.extract_min()
        sortMin = self._sort_min()
        if not self.heap.is_empty():
            heapMin = self.heap.minimum()
            if _vert_leq(heapMin, sortMin):
                return self.heap.extract_min()
        while True:
            self.size -= 1
            if not (self.size > 0 and self.keys[self.order[self.size - 1]] is None):
                break
        return sortMin

    def minimum(self):
        if self.size == 0:
            return self.heap.minimum()
        sortMin = self._sort_min()
        if not self.heap.is_empty():
            heapMin = self.heap.minimum()
            if _vert_leq(heapMin, sortMin):
                return heapMin
        return sortMin

    def delete(self, curr):
        if curr >= 0:
            self.heap.delete(curr)
            return
        curr = -(curr + 1)
        self.keys[curr] = None
        while self.size > 0 and self.keys[self.order[self.size - 1]] is None:
            self.size -= 1


# ---------------------------------------------------------------------------------------
# dict.c: the edge dictionary, a sorted doubly-linked list


class _DictNode:
    __slots__ = ("key", "next", "prev")

    def __init__(self, key):
        self.key = key
        self.next = self.prev = self


class _Dict:
    def __init__(self, tess):
        self.head = _DictNode(None)
        self.tess = tess

    def insert_before(self, node, key):
        tess = self.tess
        while True:
            node = node.prev
            if node.key is None or _edge_leq(tess, node.key, key):
                break
        newNode = _DictNode(key)
        newNode.next = node.next
        node.next.prev = newNode
        newNode.prev = node
        node.next = newNode
        return newNode

    def insert(self, key):
        return self.insert_before(self.head, key)

    @staticmethod
    def delete(node):
        node.next.prev = node.prev
        node.prev.next = node.next

    def search(self, key):
        node = self.head
        tess = self.tess
        while True:
            node = node.next
            if node.key is None or _edge_leq(tess, key, node.key):
                return node

    def min(self):
        return self.head.next


# ---------------------------------------------------------------------------------------
# sweep.c


class _ActiveRegion:
    __slots__ = ("eUp", "nodeUp", "windingNumber", "inside", "sentinel", "dirty", "fixUpperEdge")

    def __init__(self):
        self.eUp = self.nodeUp = None
        self.windingNumber = 0
        self.inside = self.sentinel = self.dirty = self.fixUpperEdge = False


def _region_below(r):
    return r.nodeUp.prev.key


def _region_above(r):
    return r.nodeUp.next.key


def _add_winding(eDst, eSrc):
    eDst.winding += eSrc.winding
    eDst.Sym.winding += eSrc.Sym.winding


def _edge_leq(tess, reg1, reg2):
    event = tess.event
    e1 = reg1.eUp
    e2 = reg2.eUp
    if e1.Dst is event:
        if e2.Dst is event:
            # two edges right of the sweep line meeting at the event: sort by slope
            if _vert_leq(e1.Org, e2.Org):
                return _edge_sign(e2.Dst, e1.Org, e2.Org) <= 0
            return _edge_sign(e1.Dst, e2.Org, e1.Org) >= 0
        return _edge_sign(e2.Dst, event, e2.Org) <= 0
    if e2.Dst is event:
        return _edge_sign(e1.Dst, event, e1.Org) >= 0
    t1 = _edge_eval(e1.Dst, event, e1.Org)
    t2 = _edge_eval(e2.Dst, event, e2.Org)
    return t1 >= t2


def _delete_region(tess, reg):
    reg.eUp.activeRegion = None
    tess.dict.delete(reg.nodeUp)


def _fix_upper_edge(reg, newEdge):
    _mesh_delete(reg.eUp)
    reg.fixUpperEdge = False
    reg.eUp = newEdge
    newEdge.activeRegion = reg


def _top_left_region(reg):
    org = reg.eUp.Org
    while True:
        reg = _region_above(reg)
        if reg.eUp.Org is not org:
            break
    if reg.fixUpperEdge:
        e = _mesh_connect(_region_below(reg).eUp.Sym, reg.eUp.Lnext)
        _fix_upper_edge(reg, e)
        reg = _region_above(reg)
    return reg


def _top_right_region(reg):
    dst = reg.eUp.Dst
    while True:
        reg = _region_above(reg)
        if reg.eUp.Dst is not dst:
            return reg


def _add_region_below(tess, regAbove, eNewUp):
    regNew = _ActiveRegion()
    regNew.eUp = eNewUp
    regNew.nodeUp = tess.dict.insert_before(regAbove.nodeUp, regNew)
    eNewUp.activeRegion = regNew
    return regNew


def _is_winding_inside(tess, n):
    rule = tess.windingRule
    if rule == _e.GLU_TESS_WINDING_ODD:
        return bool(n & 1)
    if rule == _e.GLU_TESS_WINDING_NONZERO:
        return n != 0
    if rule == _e.GLU_TESS_WINDING_POSITIVE:
        return n > 0
    if rule == _e.GLU_TESS_WINDING_NEGATIVE:
        return n < 0
    return n >= 2 or n <= -2  # GLU_TESS_WINDING_ABS_GEQ_TWO


def _compute_winding(tess, reg):
    reg.windingNumber = _region_above(reg).windingNumber + reg.eUp.winding
    reg.inside = _is_winding_inside(tess, reg.windingNumber)


def _finish_region(tess, reg):
    e = reg.eUp
    f = e.Lface
    f.inside = reg.inside
    f.anEdge = e
    _delete_region(tess, reg)


def _finish_left_regions(tess, regFirst, regLast):
    regPrev = regFirst
    ePrev = regFirst.eUp
    while regPrev is not regLast:
        regPrev.fixUpperEdge = False
        reg = _region_below(regPrev)
        e = reg.eUp
        if e.Org is not ePrev.Org:
            if not reg.fixUpperEdge:
                _finish_region(tess, regPrev)
                break
            e = _mesh_connect(ePrev.Lprev, e.Sym)
            _fix_upper_edge(reg, e)
        if ePrev.Onext is not e:
            _mesh_splice(e.Oprev, e)
            _mesh_splice(ePrev, e)
        _finish_region(tess, regPrev)
        ePrev = reg.eUp
        regPrev = reg
    return ePrev


def _add_right_edges(tess, regUp, eFirst, eLast, eTopLeft, cleanUp):
    e = eFirst
    while True:
        _add_region_below(tess, regUp, e.Sym)
        e = e.Onext
        if e is eLast:
            break
    if eTopLeft is None:
        eTopLeft = _region_below(regUp).eUp.Rprev
    regPrev = regUp
    ePrev = eTopLeft
    firstTime = True
    while True:
        reg = _region_below(regPrev)
        e = reg.eUp.Sym
        if e.Org is not ePrev.Org:
            break
        if e.Onext is not ePrev:
            _mesh_splice(e.Oprev, e)
            _mesh_splice(ePrev.Oprev, e)
        reg.windingNumber = regPrev.windingNumber - e.winding
        reg.inside = _is_winding_inside(tess, reg.windingNumber)
        regPrev.dirty = True
        if not firstTime and _check_for_right_splice(tess, regPrev):
            _add_winding(e, ePrev)
            _delete_region(tess, regPrev)
            _mesh_delete(ePrev)
        firstTime = False
        regPrev = reg
        ePrev = e
    regPrev.dirty = True
    if cleanUp:
        _walk_dirty_regions(tess, regPrev)


def _call_combine(tess, isect, data, weights, needed):
    coords = list(isect.coords)  # a copy, in case the callback changes it
    isect.data = tess._combine(coords, data, weights)
    if isect.data is _NULL:
        if not needed:
            isect.data = data[0]
        elif not tess.fatalError:
            # two edges intersect, and nobody gave the callback to make the new vertex
            tess._error(_e.GLU_TESS_NEED_COMBINE_CALLBACK)
            tess.fatalError = True


def _splice_merge_vertices(tess, e1, e2):
    data = [e1.Org.data, e2.Org.data, _NULL, _NULL]
    _call_combine(tess, e1.Org, data, [0.5, 0.5, 0.0, 0.0], False)
    _mesh_splice(e1, e2)


def _vertex_weights(isect, org, dst, weights, at):
    t1 = _vert_l1dist(org, isect)
    t2 = _vert_l1dist(dst, isect)
    # C stores the weights as GLfloat and uses the rounded values
    w0 = float(_np.float32(0.5 * t2 / (t1 + t2)))
    w1 = float(_np.float32(0.5 * t1 / (t1 + t2)))
    weights[at] = w0
    weights[at + 1] = w1
    c = isect.coords
    oc, dc = org.coords, dst.coords
    c[0] += w0 * oc[0] + w1 * dc[0]
    c[1] += w0 * oc[1] + w1 * dc[1]
    c[2] += w0 * oc[2] + w1 * dc[2]


def _get_intersect_data(tess, isect, orgUp, dstUp, orgLo, dstLo):
    data = [orgUp.data, dstUp.data, orgLo.data, dstLo.data]
    weights = [0.0, 0.0, 0.0, 0.0]
    isect.coords[0] = isect.coords[1] = isect.coords[2] = 0.0
    _vertex_weights(isect, orgUp, dstUp, weights, 0)
    _vertex_weights(isect, orgLo, dstLo, weights, 2)
    _call_combine(tess, isect, data, weights, True)


def _check_for_right_splice(tess, regUp):
    regLo = _region_below(regUp)
    eUp = regUp.eUp
    eLo = regLo.eUp
    if _vert_leq(eUp.Org, eLo.Org):
        if _edge_sign(eLo.Dst, eUp.Org, eLo.Org) > 0:
            return False
        # eUp.Org appears to be below eLo
        if not _vert_eq(eUp.Org, eLo.Org):
            _mesh_split_edge(eLo.Sym)
            _mesh_splice(eUp, eLo.Oprev)
            regUp.dirty = regLo.dirty = True
        elif eUp.Org is not eLo.Org:
            tess.pq.delete(eUp.Org.pqHandle)
            _splice_merge_vertices(tess, eLo.Oprev, eUp)
    else:
        if _edge_sign(eUp.Dst, eLo.Org, eUp.Org) < 0:
            return False
        # eLo.Org appears to be above eUp: splice it into eUp
        _region_above(regUp).dirty = regUp.dirty = True
        _mesh_split_edge(eUp.Sym)
        _mesh_splice(eLo.Oprev, eUp)
    return True


def _check_for_left_splice(tess, regUp):
    regLo = _region_below(regUp)
    eUp = regUp.eUp
    eLo = regLo.eUp
    if _vert_leq(eUp.Dst, eLo.Dst):
        if _edge_sign(eUp.Dst, eLo.Dst, eUp.Org) < 0:
            return False
        _region_above(regUp).dirty = regUp.dirty = True
        e = _mesh_split_edge(eUp)
        _mesh_splice(eLo.Sym, e)
        e.Lface.inside = regUp.inside
    else:
        if _edge_sign(eLo.Dst, eUp.Dst, eLo.Org) > 0:
            return False
        regUp.dirty = regLo.dirty = True
        e = _mesh_split_edge(eLo)
        _mesh_splice(eUp.Lnext, eLo.Sym)
        e.Rface.inside = regUp.inside
    return True


def _check_for_intersect(tess, regUp):
    regLo = _region_below(regUp)
    eUp = regUp.eUp
    eLo = regLo.eUp
    orgUp = eUp.Org
    orgLo = eLo.Org
    dstUp = eUp.Dst
    dstLo = eLo.Dst
    event = tess.event

    if orgUp is orgLo:
        return False  # right endpoints are the same
    tMinUp = min(orgUp.t, dstUp.t)
    tMaxLo = max(orgLo.t, dstLo.t)
    if tMinUp > tMaxLo:
        return False  # t ranges do not overlap
    if _vert_leq(orgUp, orgLo):
        if _edge_sign(dstLo, orgUp, orgLo) > 0:
            return False
    else:
        if _edge_sign(dstUp, orgLo, orgUp) < 0:
            return False

    # the edges intersect, at least marginally
    isect = _Vertex()
    _edge_intersect(dstUp, orgUp, dstLo, orgLo, isect)
    if _vert_leq(isect, event):
        # slightly left of the sweep line (rounding): use the event instead
        isect.s = event.s
        isect.t = event.t
    orgMin = orgUp if _vert_leq(orgUp, orgLo) else orgLo
    if _vert_leq(orgMin, isect):
        isect.s = orgMin.s
        isect.t = orgMin.t

    if _vert_eq(isect, orgUp) or _vert_eq(isect, orgLo):
        _check_for_right_splice(tess, regUp)  # intersection at one of the right endpoints
        return False

    if ((not _vert_eq(dstUp, event) and _edge_sign(dstUp, event, isect) >= 0)
            or (not _vert_eq(dstLo, event) and _edge_sign(dstLo, event, isect) <= 0)):
        # the new upper or lower edge would pass on the wrong side of the event
        if dstLo is event:
            _mesh_split_edge(eUp.Sym)
            _mesh_splice(eLo.Sym, eUp)
            regUp = _top_left_region(regUp)
            eUp = _region_below(regUp).eUp
            _finish_left_regions(tess, _region_below(regUp), regLo)
            _add_right_edges(tess, regUp, eUp.Oprev, eUp, eUp, True)
            return True
        if dstUp is event:
            _mesh_split_edge(eLo.Sym)
            _mesh_splice(eUp.Lnext, eLo.Oprev)
            regLo = regUp
            regUp = _top_right_region(regUp)
            e = _region_below(regUp).eUp.Rprev
            regLo.eUp = eLo.Oprev
            eLo = _finish_left_regions(tess, regLo, None)
            _add_right_edges(tess, regUp, eLo.Onext, eUp.Rprev, e, True)
            return True
        # called from ConnectRightVertex: split the edge that passes on the wrong side
        if _edge_sign(dstUp, event, isect) >= 0:
            _region_above(regUp).dirty = regUp.dirty = True
            _mesh_split_edge(eUp.Sym)
            eUp.Org.s = event.s
            eUp.Org.t = event.t
        if _edge_sign(dstLo, event, isect) <= 0:
            regUp.dirty = regLo.dirty = True
            _mesh_split_edge(eLo.Sym)
            eLo.Org.s = event.s
            eLo.Org.t = event.t
        return False

    # general case: split both edges, splice into the new vertex
    _mesh_split_edge(eUp.Sym)
    _mesh_split_edge(eLo.Sym)
    _mesh_splice(eLo.Oprev, eUp)
    eUp.Org.s = isect.s
    eUp.Org.t = isect.t
    eUp.Org.pqHandle = tess.pq.insert(eUp.Org)
    _get_intersect_data(tess, eUp.Org, orgUp, dstUp, orgLo, dstLo)
    _region_above(regUp).dirty = regUp.dirty = regLo.dirty = True
    return False


def _walk_dirty_regions(tess, regUp):
    regLo = _region_below(regUp)
    while True:
        # find the lowest dirty region (walking from the bottom up)
        while regLo.dirty:
            regUp = regLo
            regLo = _region_below(regLo)
        if not regUp.dirty:
            regLo = regUp
            regUp = _region_above(regUp)
            if regUp is None or not regUp.dirty:
                return
        regUp.dirty = False
        eUp = regUp.eUp
        eLo = regLo.eUp

        if eUp.Dst is not eLo.Dst:
            if _check_for_left_splice(tess, regUp):
                if regLo.fixUpperEdge:
                    _delete_region(tess, regLo)
                    _mesh_delete(eLo)
                    regLo = _region_below(regUp)
                    eLo = regLo.eUp
                elif regUp.fixUpperEdge:
                    _delete_region(tess, regUp)
                    _mesh_delete(eUp)
                    regUp = _region_above(regLo)
                    eUp = regUp.eUp
        if eUp.Org is not eLo.Org:
            if (eUp.Dst is not eLo.Dst and not regUp.fixUpperEdge and not regLo.fixUpperEdge
                    and (eUp.Dst is tess.event or eLo.Dst is tess.event)):
                if _check_for_intersect(tess, regUp):
                    return  # WalkDirtyRegions ran recursively
            else:
                _check_for_right_splice(tess, regUp)
        if eUp.Org is eLo.Org and eUp.Dst is eLo.Dst:
            # a degenerate loop of two edges: delete it
            _add_winding(eLo, eUp)
            _delete_region(tess, regUp)
            _mesh_delete(eUp)
            regUp = _region_above(regLo)


def _connect_right_vertex(tess, regUp, eBottomLeft):
    eTopLeft = eBottomLeft.Onext
    regLo = _region_below(regUp)
    eUp = regUp.eUp
    eLo = regLo.eUp
    degenerate = False

    if eUp.Dst is not eLo.Dst:
        _check_for_intersect(tess, regUp)

    if _vert_eq(eUp.Org, tess.event):
        _mesh_splice(eTopLeft.Oprev, eUp)
        regUp = _top_left_region(regUp)
        eTopLeft = _region_below(regUp).eUp
        _finish_left_regions(tess, _region_below(regUp), regLo)
        degenerate = True
    if _vert_eq(eLo.Org, tess.event):
        _mesh_splice(eBottomLeft, eLo.Oprev)
        eBottomLeft = _finish_left_regions(tess, regLo, None)
        degenerate = True
    if degenerate:
        _add_right_edges(tess, regUp, eBottomLeft.Onext, eTopLeft, eTopLeft, True)
        return

    # add a temporary, fixable edge to the closer of eLo.Org, eUp.Org
    if _vert_leq(eLo.Org, eUp.Org):
        eNew = eLo.Oprev
    else:
        eNew = eUp
    eNew = _mesh_connect(eBottomLeft.Lprev, eNew)
    _add_right_edges(tess, regUp, eNew, eNew.Onext, eNew.Onext, False)
    eNew.Sym.activeRegion.fixUpperEdge = True
    _walk_dirty_regions(tess, regUp)


def _connect_left_degenerate(tess, regUp, vEvent):
    e = regUp.eUp
    if _vert_eq(e.Org, vEvent):
        # unreachable while coincident vertices are merged first (TOLERANCE_NONZERO)
        _splice_merge_vertices(tess, e, vEvent.anEdge)
        return
    if not _vert_eq(e.Dst, vEvent):
        # general case: splice vEvent into the edge e which passes through it
        _mesh_split_edge(e.Sym)
        if regUp.fixUpperEdge:
            _mesh_delete(e.Onext)
            regUp.fixUpperEdge = False
        _mesh_splice(vEvent.anEdge, e)
        _sweep_event(tess, vEvent)
        return
    # vEvent coincides with e.Dst, already processed (TOLERANCE_NONZERO only)
    regUp = _top_right_region(regUp)
    reg = _region_below(regUp)
    eTopRight = reg.eUp.Sym
    eTopLeft = eLast = eTopRight.Onext
    if reg.fixUpperEdge:
        _delete_region(tess, reg)
        _mesh_delete(eTopRight)
        eTopRight = eTopLeft.Oprev
    _mesh_splice(vEvent.anEdge, eTopRight)
    if not _edge_goes_left(eTopLeft):
        eTopLeft = None
    _add_right_edges(tess, regUp, eTopRight.Onext, eLast, eTopLeft, True)


def _connect_left_vertex(tess, vEvent):
    tmp = _ActiveRegion()
    tmp.eUp = vEvent.anEdge.Sym
    regUp = tess.dict.search(tmp).key
    regLo = _region_below(regUp)
    eUp = regUp.eUp
    eLo = regLo.eUp

    if _edge_sign(eUp.Dst, vEvent, eUp.Org) == 0:
        _connect_left_degenerate(tess, regUp, vEvent)
        return

    reg = regUp if _vert_leq(eLo.Dst, eUp.Dst) else regLo
    if regUp.inside or reg.fixUpperEdge:
        if reg is regUp:
            eNew = _mesh_connect(vEvent.anEdge.Sym, eUp.Lnext)
        else:
            eNew = _mesh_connect(eLo.Dnext, vEvent.anEdge).Sym
        if reg.fixUpperEdge:
            _fix_upper_edge(reg, eNew)
        else:
            _compute_winding(tess, _add_region_below(tess, regUp, eNew))
        _sweep_event(tess, vEvent)
    else:
        # outside the polygon: no need to connect vEvent to the rest of the mesh
        _add_right_edges(tess, regUp, vEvent.anEdge, vEvent.anEdge, None, True)


def _sweep_event(tess, vEvent):
    tess.event = vEvent
    e = vEvent.anEdge
    while e.activeRegion is None:
        e = e.Onext
        if e is vEvent.anEdge:
            # all edges go right: not incident to any processed edge
            _connect_left_vertex(tess, vEvent)
            return
    regUp = _top_left_region(e.activeRegion)
    reg = _region_below(regUp)
    eTopLeft = reg.eUp
    eBottomLeft = _finish_left_regions(tess, reg, None)
    if eBottomLeft.Onext is eTopLeft:
        _connect_right_vertex(tess, regUp, eBottomLeft)  # no right-going edges
    else:
        _add_right_edges(tess, regUp, eBottomLeft.Onext, eTopLeft, eTopLeft, True)


def _add_sentinel(tess, t):
    reg = _ActiveRegion()
    e = _mesh_make_edge(tess.mesh)
    e.Org.s = _SENTINEL_COORD
    e.Org.t = t
    e.Dst.s = -_SENTINEL_COORD
    e.Dst.t = t
    tess.event = e.Dst
    reg.eUp = e
    reg.sentinel = True
    reg.nodeUp = tess.dict.insert(reg)


def _remove_degenerate_edges(tess):
    eHead = tess.mesh.eHead
    e = eHead.next
    while e is not eHead:
        eNext = e.next
        eLnext = e.Lnext
        if _vert_eq(e.Org, e.Dst) and e.Lnext.Lnext is not e:
            # zero-length edge, contour has at least 3 edges
            _splice_merge_vertices(tess, eLnext, e)
            _mesh_delete(e)
            e = eLnext
            eLnext = e.Lnext
        if eLnext.Lnext is e:
            # degenerate contour (one or two edges)
            if eLnext is not e:
                if eLnext is eNext or eLnext is eNext.Sym:
                    eNext = eNext.next
                _mesh_delete(eLnext)
            if e is eNext or e is eNext.Sym:
                eNext = eNext.next
            _mesh_delete(e)
        e = eNext


def _init_priority_q(tess):
    pq = tess.pq = _PQ()
    vHead = tess.mesh.vHead
    v = vHead.next
    while v is not vHead:
        v.pqHandle = pq.insert(v)
        v = v.next
    pq.init()


def _remove_degenerate_faces(mesh):
    f = mesh.fHead.next
    while f is not mesh.fHead:
        fNext = f.next
        e = f.anEdge
        if e.Lnext.Lnext is e:
            _add_winding(e.Onext, e)  # a face with only two edges
            _mesh_delete(e)
        f = fNext


def _compute_interior(tess):
    tess.fatalError = False
    _remove_degenerate_edges(tess)
    _init_priority_q(tess)
    tess.dict = _Dict(tess)
    _add_sentinel(tess, -_SENTINEL_COORD)
    _add_sentinel(tess, _SENTINEL_COORD)
    pq = tess.pq
    while True:
        v = pq.extract_min()
        if v is None:
            break
        while True:
            vNext = pq.minimum()
            if vNext is None or not _vert_eq(vNext, v):
                break
            # merge all vertices at exactly the same location
            vNext = pq.extract_min()
            _splice_merge_vertices(tess, v.anEdge, vNext.anEdge)
        _sweep_event(tess, v)
    tess.event = tess.dict.min().key.eUp.Org
    while True:  # DoneEdgeDict: the sentinels and at most one fixable edge remain
        reg = tess.dict.min().key
        if reg is None:
            break
        _delete_region(tess, reg)
    tess.dict = None
    tess.pq = None
    _remove_degenerate_faces(tess.mesh)


# ---------------------------------------------------------------------------------------
# normal.c


def _long_axis(v):
    i = 0
    if abs(v[1]) > abs(v[0]):
        i = 1
    if abs(v[2]) > abs(v[i]):
        i = 2
    return i


def _compute_normal(tess, norm):
    vHead = tess.mesh.vHead
    maxVal = [-2 * GLU_TESS_MAX_COORD] * 3
    minVal = [2 * GLU_TESS_MAX_COORD] * 3
    maxVert = [None] * 3
    minVert = [None] * 3
    v = vHead.next
    while v is not vHead:
        for i in range(3):
            c = v.coords[i]
            if c < minVal[i]:
                minVal[i] = c
                minVert[i] = v
            if c > maxVal[i]:
                maxVal[i] = c
                maxVert[i] = v
        v = v.next
    i = 0
    if maxVal[1] - minVal[1] > maxVal[0] - minVal[0]:
        i = 1
    if maxVal[2] - minVal[2] > maxVal[i] - minVal[i]:
        i = 2
    if minVal[i] >= maxVal[i]:
        norm[0], norm[1], norm[2] = 0.0, 0.0, 1.0  # all vertices the same
        return
    # the third vertex that makes the triangle of largest area
    maxLen2 = 0.0
    v1 = minVert[i].coords
    v2 = maxVert[i].coords
    d1 = [v1[0] - v2[0], v1[1] - v2[1], v1[2] - v2[2]]
    v = vHead.next
    while v is not vHead:
        c = v.coords
        d2 = [c[0] - v2[0], c[1] - v2[1], c[2] - v2[2]]
        tNorm = [d1[1] * d2[2] - d1[2] * d2[1],
                 d1[2] * d2[0] - d1[0] * d2[2],
                 d1[0] * d2[1] - d1[1] * d2[0]]
        tLen2 = tNorm[0] * tNorm[0] + tNorm[1] * tNorm[1] + tNorm[2] * tNorm[2]
        if tLen2 > maxLen2:
            maxLen2 = tLen2
            norm[0], norm[1], norm[2] = tNorm
        v = v.next
    if maxLen2 <= 0:
        # all points on one line: any decent normal will do
        norm[0] = norm[1] = norm[2] = 0.0
        norm[_long_axis(d1)] = 1.0


def _check_orientation(tess):
    mesh = tess.mesh
    area = 0.0
    f = mesh.fHead.next
    while f is not mesh.fHead:
        e = f.anEdge
        if e.winding > 0:
            while True:
                area += (e.Org.s - e.Dst.s) * (e.Org.t + e.Dst.t)
                e = e.Lnext
                if e is f.anEdge:
                    break
        f = f.next
    if area < 0:
        # reverse the orientation by flipping all the t coordinates
        v = mesh.vHead.next
        while v is not mesh.vHead:
            v.t = -v.t
            v = v.next
        tess.tUnit = [-x for x in tess.tUnit]


def _project_polygon(tess):
    norm = list(tess.normal)
    computedNormal = False
    if norm[0] == 0 and norm[1] == 0 and norm[2] == 0:
        _compute_normal(tess, norm)
        computedNormal = True
    i = _long_axis(norm)
    # project perpendicular to a coordinate axis (better numerically)
    sUnit = [0.0, 0.0, 0.0]
    tUnit = [0.0, 0.0, 0.0]
    sUnit[(i + 1) % 3] = 1.0
    sUnit[(i + 2) % 3] = 0.0
    tUnit[(i + 1) % 3] = -0.0 if norm[i] > 0 else 0.0
    tUnit[(i + 2) % 3] = 1.0 if norm[i] > 0 else -1.0
    tess.sUnit = sUnit
    tess.tUnit = tUnit
    vHead = tess.mesh.vHead
    v = vHead.next
    while v is not vHead:
        c = v.coords
        v.s = c[0] * sUnit[0] + c[1] * sUnit[1] + c[2] * sUnit[2]
        v.t = c[0] * tUnit[0] + c[1] * tUnit[1] + c[2] * tUnit[2]
        v = v.next
    if computedNormal:
        _check_orientation(tess)


# ---------------------------------------------------------------------------------------
# tessmono.c


def _tessellate_mono_region(face):
    up = face.anEdge
    while _vert_leq(up.Dst, up.Org):
        up = up.Lprev
    while _vert_leq(up.Org, up.Dst):
        up = up.Lnext
    lo = up.Lprev
    while up.Lnext is not lo:
        if _vert_leq(up.Dst, lo.Org):
            # up.Dst is on the left: make triangles from lo.Org
            while lo.Lnext is not up and (_edge_goes_left(lo.Lnext)
                                          or _edge_sign(lo.Org, lo.Dst, lo.Lnext.Dst) <= 0):
                lo = _mesh_connect(lo.Lnext, lo).Sym
            lo = lo.Lprev
        else:
            # lo.Org is on the left: make CCW triangles from up.Dst
            while lo.Lnext is not up and (_edge_goes_right(up.Lprev)
                                          or _edge_sign(up.Dst, up.Org, up.Lprev.Org) >= 0):
                up = _mesh_connect(up, up.Lprev).Sym
            up = up.Lnext
    # lo.Org == up.Dst is the leftmost vertex: fan the rest from it
    while lo.Lnext.Lnext is not up:
        lo = _mesh_connect(lo.Lnext, lo).Sym


def _tessellate_interior(mesh):
    f = mesh.fHead.next
    while f is not mesh.fHead:
        nxt = f.next  # not the new triangles
        if f.inside:
            _tessellate_mono_region(f)
        f = nxt


def _set_winding_number(mesh, value, keepOnlyBoundary):
    e = mesh.eHead.next
    while e is not mesh.eHead:
        eNext = e.next
        if e.Rface.inside != e.Lface.inside:
            e.winding = value if e.Lface.inside else -value  # a boundary edge
        elif not keepOnlyBoundary:
            e.winding = 0
        else:
            _mesh_delete(e)
        e = eNext


# ---------------------------------------------------------------------------------------
# render.c


def _marked(f):
    return not f.inside or f.marked


def _maximum_fan(eOrig):
    size = 0
    trail = None
    e = eOrig
    while not _marked(e.Lface):
        f = e.Lface
        f.trail, trail, f.marked = trail, f, True
        size += 1
        e = e.Onext
    e = eOrig
    while not _marked(e.Rface):
        f = e.Rface
        f.trail, trail, f.marked = trail, f, True
        size += 1
        e = e.Oprev
    while trail is not None:
        trail.marked = False
        trail = trail.trail
    return size, e, _render_fan


def _maximum_strip(eOrig):
    headSize = tailSize = 0
    trail = None
    e = eOrig
    while not _marked(e.Lface):
        f = e.Lface
        f.trail, trail, f.marked = trail, f, True
        tailSize += 1
        e = e.Dprev
        if _marked(e.Lface):
            break
        f = e.Lface
        f.trail, trail, f.marked = trail, f, True
        tailSize += 1
        e = e.Onext
    eTail = e
    e = eOrig
    while not _marked(e.Rface):
        f = e.Rface
        f.trail, trail, f.marked = trail, f, True
        headSize += 1
        e = e.Oprev
        if _marked(e.Rface):
            break
        f = e.Rface
        f.trail, trail, f.marked = trail, f, True
        headSize += 1
        e = e.Dnext
    eHead = e
    size = tailSize + headSize
    if tailSize % 2 == 0:
        eStart = eTail.Sym
    elif headSize % 2 == 0:
        eStart = eHead
    else:
        # both sides odd: shorten one, starting from eHead to keep eOrig.Lface
        size -= 1
        eStart = eHead.Onext
    while trail is not None:
        trail.marked = False
        trail = trail.trail
    return size, eStart, _render_strip


def _render_triangle(tess, e, size):
    f = e.Lface
    f.trail, tess.lonelyTriList, f.marked = tess.lonelyTriList, f, True


def _render_lonely_triangles(tess, f):
    edgeState = -1  # force the edge flag out before the first vertex
    tess._begin(_e.GL_TRIANGLES)
    while f is not None:
        e = f.anEdge
        while True:
            if tess.flagBoundary:
                newState = int(not e.Rface.inside)
                if edgeState != newState:
                    edgeState = newState
                    tess._edge_flag(edgeState)
            tess._vertex(e.Org.data)
            e = e.Lnext
            if e is f.anEdge:
                break
        f = f.trail
    tess._end()


def _render_fan(tess, e, size):
    tess._begin(_e.GL_TRIANGLE_FAN)
    tess._vertex(e.Org.data)
    tess._vertex(e.Dst.data)
    while not _marked(e.Lface):
        e.Lface.marked = True
        e = e.Onext
        tess._vertex(e.Dst.data)
    tess._end()


def _render_strip(tess, e, size):
    tess._begin(_e.GL_TRIANGLE_STRIP)
    tess._vertex(e.Org.data)
    tess._vertex(e.Dst.data)
    while not _marked(e.Lface):
        e.Lface.marked = True
        e = e.Dprev
        tess._vertex(e.Org.data)
        if _marked(e.Lface):
            break
        e.Lface.marked = True
        e = e.Onext
        tess._vertex(e.Dst.data)
    tess._end()


def _render_maximum_face_group(tess, fOrig):
    e = fOrig.anEdge
    best = (1, e, _render_triangle)
    if not tess.flagBoundary:
        for cand in (_maximum_fan(e), _maximum_fan(e.Lnext), _maximum_fan(e.Lprev),
                     _maximum_strip(e), _maximum_strip(e.Lnext), _maximum_strip(e.Lprev)):
            if cand[0] > best[0]:
                best = cand
    size, eStart, render = best
    render(tess, eStart, size)


def _render_mesh(tess, mesh):
    tess.lonelyTriList = None
    f = mesh.fHead.next
    while f is not mesh.fHead:
        f.marked = False
        f = f.next
    f = mesh.fHead.next
    while f is not mesh.fHead:
        if f.inside and not f.marked:
            _render_maximum_face_group(tess, f)
        f = f.next
    if tess.lonelyTriList is not None:
        _render_lonely_triangles(tess, tess.lonelyTriList)
        tess.lonelyTriList = None


def _render_boundary(tess, mesh):
    f = mesh.fHead.next
    while f is not mesh.fHead:
        if f.inside:
            tess._begin(_e.GL_LINE_LOOP)
            e = f.anEdge
            while True:
                tess._vertex(e.Org.data)
                e = e.Lnext
                if e is f.anEdge:
                    break
            tess._end()
        f = f.next


_SIGN_INCONSISTENT = 2


def _cache_normal(tess, norm, check):
    """render.c's ComputeNormal over the vertex cache (a fan from the first vertex)."""
    cache = tess.cache
    v0 = cache[0][0]
    sign = 0
    if not check:
        norm[0] = norm[1] = norm[2] = 0.0
    c = cache[1][0]
    xc, yc, zc = c[0] - v0[0], c[1] - v0[1], c[2] - v0[2]
    for k in range(2, len(cache)):
        xp, yp, zp = xc, yc, zc
        c = cache[k][0]
        xc, yc, zc = c[0] - v0[0], c[1] - v0[1], c[2] - v0[2]
        n0 = yp * zc - zp * yc
        n1 = zp * xc - xp * zc
        n2 = xp * yc - yp * xc
        dot = n0 * norm[0] + n1 * norm[1] + n2 * norm[2]
        if not check:
            # reverse back-facing triangles' contribution (self-intersecting polygons)
            if dot >= 0:
                norm[0] += n0
                norm[1] += n1
                norm[2] += n2
            else:
                norm[0] -= n0
                norm[1] -= n1
                norm[2] -= n2
        elif dot != 0:
            if dot > 0:
                if sign < 0:
                    return _SIGN_INCONSISTENT
                sign = 1
            else:
                if sign > 0:
                    return _SIGN_INCONSISTENT
                sign = -1
    return sign


def _render_cache(tess):
    """The fast path for one contour that is a fan from its first vertex."""
    cache = tess.cache
    if len(cache) < 3:
        return True  # degenerate contour: no output
    norm = list(tess.normal)
    if norm[0] == 0 and norm[1] == 0 and norm[2] == 0:
        _cache_normal(tess, norm, False)
    sign = _cache_normal(tess, norm, True)
    if sign == _SIGN_INCONSISTENT:
        return False
    if sign == 0:
        return True  # all triangles degenerate
    rule = tess.windingRule
    if rule == _e.GLU_TESS_WINDING_POSITIVE and sign < 0:
        return True
    if rule == _e.GLU_TESS_WINDING_NEGATIVE and sign > 0:
        return True
    if rule == _e.GLU_TESS_WINDING_ABS_GEQ_TWO:
        return True
    if tess.boundaryOnly:
        tess._begin(_e.GL_LINE_LOOP)
    else:
        tess._begin(_e.GL_TRIANGLE_FAN if len(cache) > 3 else _e.GL_TRIANGLES)
    tess._vertex(cache[0][1])
    if sign > 0:
        for k in range(1, len(cache)):
            tess._vertex(cache[k][1])
    else:
        for k in range(len(cache) - 1, 0, -1):
            tess._vertex(cache[k][1])
    tess._end()
    return True


# ---------------------------------------------------------------------------------------
# tess.c: the API


_CALLBACKS = {
    _e.GLU_TESS_BEGIN: "begin", _e.GLU_TESS_BEGIN_DATA: "beginData",
    _e.GLU_TESS_EDGE_FLAG: "edgeFlag", _e.GLU_TESS_EDGE_FLAG_DATA: "edgeFlagData",
    _e.GLU_TESS_VERTEX: "vertex", _e.GLU_TESS_VERTEX_DATA: "vertexData",
    _e.GLU_TESS_END: "end", _e.GLU_TESS_END_DATA: "endData",
    _e.GLU_TESS_ERROR: "error", _e.GLU_TESS_ERROR_DATA: "errorData",
    _e.GLU_TESS_COMBINE: "combine", _e.GLU_TESS_COMBINE_DATA: "combineData",
}
_WINDING_RULES = (_e.GLU_TESS_WINDING_ODD, _e.GLU_TESS_WINDING_NONZERO,
                  _e.GLU_TESS_WINDING_POSITIVE, _e.GLU_TESS_WINDING_NEGATIVE,
                  _e.GLU_TESS_WINDING_ABS_GEQ_TWO)


def _py(data):
    return None if data is _NULL else data


class GLUtesselator:
    """One tessellator object (tess.h's GLUtesselator)."""

    def __init__(self):
        self.state = _T_DORMANT
        self.normal = [0.0, 0.0, 0.0]
        self.relTolerance = 0.0
        self.windingRule = _e.GLU_TESS_WINDING_ODD
        self.flagBoundary = False
        self.boundaryOnly = False
        self.callbacks = dict.fromkeys(_CALLBACKS.values())
        self.polygonData = _NULL
        self.mesh = None
        self.lastEdge = None
        self.cache = []  # [(coords, data)]
        self.emptyCache = False
        self.fatalError = False
        self.event = None
        self.dict = self.pq = None
        self.lonelyTriList = None
        self.sUnit = self.tUnit = None

    # CALL_*_OR_*_DATA: the _DATA form wins when both are set
    def _begin(self, type_):
        cb = self.callbacks
        if cb["beginData"] is not None:
            cb["beginData"](type_, _py(self.polygonData))
        elif cb["begin"] is not None:
            cb["begin"](type_)

    def _vertex(self, data):
        cb = self.callbacks
        if cb["vertexData"] is not None:
            if self.polygonData is _NULL:  # PyOpenGL drops a NULL polygon-data argument
                cb["vertexData"](_py(data))
            else:
                cb["vertexData"](_py(data), self.polygonData)
        elif cb["vertex"] is not None:
            cb["vertex"](_py(data))

    def _end(self):
        cb = self.callbacks
        if cb["endData"] is not None:
            cb["endData"](_py(self.polygonData))
        elif cb["end"] is not None:
            cb["end"]()

    def _edge_flag(self, flag):
        cb = self.callbacks
        if cb["edgeFlagData"] is not None:
            cb["edgeFlagData"](flag, _py(self.polygonData))
        elif cb["edgeFlag"] is not None:
            cb["edgeFlag"](flag)

    def _error(self, errno):
        cb = self.callbacks
        if cb["errorData"] is not None:
            cb["errorData"](errno, _py(self.polygonData))
        elif cb["error"] is not None:
            cb["error"](errno)

    def _combine(self, coords, data, weights):
        cb = self.callbacks
        fn = cb["combineData"] or cb["combine"]
        if fn is None:
            return _NULL
        # PyOpenGL hands over copies as arrays and the original vertex objects
        args = (_np.array(coords, dtype=_np.float64), [_py(d) for d in data],
                _np.array(weights, dtype=_np.float32))
        if cb["combineData"] is not None:
            return fn(*args, _py(self.polygonData))
        return fn(*args)

    def _has_render_callbacks(self):
        cb = self.callbacks
        return any(cb[k] is not None for k in ("begin", "end", "vertex", "edgeFlag", "beginData",
                                                "endData", "vertexData", "edgeFlagData"))

    # state machine
    def _make_dormant(self):
        self.state = _T_DORMANT
        self.lastEdge = None
        self.mesh = None

    def _require_state(self, newState):
        while self.state != newState:
            if self.state < newState:
                if self.state == _T_DORMANT:
                    self._error(_e.GLU_TESS_MISSING_BEGIN_POLYGON)
                    gluTessBeginPolygon(self, _NULL)
                elif self.state == _T_IN_POLYGON:
                    self._error(_e.GLU_TESS_MISSING_BEGIN_CONTOUR)
                    gluTessBeginContour(self)
            else:
                if self.state == _T_IN_CONTOUR:
                    self._error(_e.GLU_TESS_MISSING_END_CONTOUR)
                    gluTessEndContour(self)
                elif self.state == _T_IN_POLYGON:
                    self._error(_e.GLU_TESS_MISSING_END_POLYGON)
                    self._make_dormant()  # gluTessEndPolygon is too much work

    def _add_vertex(self, coords, data):
        e = self.lastEdge
        if e is None:
            e = _mesh_make_edge(self.mesh)  # a self-loop: one vertex, one edge
            _mesh_splice(e, e.Sym)
        else:
            _mesh_split_edge(e)
            e = e.Lnext
        e.Org.data = data
        e.Org.coords = list(coords)
        # a CCW contour adds +1 to the winding number of the region inside it
        e.winding = 1
        e.Sym.winding = -1
        self.lastEdge = e

    def _empty_cache(self):
        self.mesh = _Mesh()
        for coords, data in self.cache:
            self._add_vertex(coords, data)
        self.cache = []
        self.emptyCache = False


GLUtessellator = GLUtesselator


def gluNewTess():
    return GLUtesselator()


def gluDeleteTess(tess):
    tess._require_state(_T_DORMANT)


def gluTessProperty(tess, which, value):
    if which == _e.GLU_TESS_TOLERANCE:
        if 0.0 <= value <= 1.0:
            tess.relTolerance = float(value)
            return
    elif which == _e.GLU_TESS_WINDING_RULE:
        if value >= 0 and int(value) == value:  # C: (GLenum) value must give value back
            if int(value) in _WINDING_RULES:
                tess.windingRule = int(value)
                return
            # libGLU falls through into GLU_TESS_BOUNDARY_ONLY here (a missing break)
            tess.boundaryOnly = value != 0
            return
    elif which == _e.GLU_TESS_BOUNDARY_ONLY:
        tess.boundaryOnly = value != 0
        return
    else:
        tess._error(_e.GLU_INVALID_ENUM)
        return
    tess._error(_e.GLU_INVALID_VALUE)


def gluGetTessProperty(tess, which, data=None):
    """The property as a float, as PyOpenGL returns it."""
    if which == _e.GLU_TESS_TOLERANCE:
        value = tess.relTolerance
    elif which == _e.GLU_TESS_WINDING_RULE:
        value = float(tess.windingRule)
    elif which == _e.GLU_TESS_BOUNDARY_ONLY:
        value = float(tess.boundaryOnly)
    else:
        value = 0.0
        tess._error(_e.GLU_INVALID_ENUM)
    if data is not None:
        _np.asarray(data).reshape(-1)[0] = value
    return value


def gluTessNormal(tess, x, y, z):
    tess.normal = [float(x), float(y), float(z)]


def gluTessCallback(tess, which, function):
    name = _CALLBACKS.get(int(which))
    if name is None:
        # PyOpenGL refuses a callback type it has no ctypes signature for
        raise ValueError(f"Don't have a registered callback type for {which!r}")
    if function is not None and not callable(function):
        raise TypeError(f"Require a callable callback, got:  {function}")
    tess.callbacks[name] = function
    if name in ("edgeFlag", "edgeFlagData"):
        # with edge flags everything goes out as separate triangles
        tess.flagBoundary = function is not None


def gluTessBeginPolygon(tess, data):
    tess._require_state(_T_DORMANT)
    tess.state = _T_IN_POLYGON
    tess.cache = []
    tess.emptyCache = False
    tess.mesh = None
    tess.polygonData = data


def gluTessBeginContour(tess):
    tess._require_state(_T_IN_POLYGON)
    tess.state = _T_IN_CONTOUR
    tess.lastEdge = None
    if tess.cache:
        # only a flag, so that empty contours (gluNextContour) do not confuse the cache
        tess.emptyCache = True


def gluTessEndContour(tess):
    tess._require_state(_T_IN_CONTOUR)
    tess.state = _T_IN_POLYGON


def gluTessVertex(tess, location, data=None):
    loc = _np.asarray(location, dtype=_np.float64).reshape(-1)
    if loc.size != 3:
        raise ValueError(f"Require 3 doubles for array location, got: {location}")
    tess._require_state(_T_IN_CONTOUR)
    if tess.emptyCache:
        tess._empty_cache()
        tess.lastEdge = None
    tooLarge = False
    clamped = []
    for x in loc.tolist():
        if x < -GLU_TESS_MAX_COORD:
            x = -GLU_TESS_MAX_COORD
            tooLarge = True
        if x > GLU_TESS_MAX_COORD:
            x = GLU_TESS_MAX_COORD
            tooLarge = True
        clamped.append(x)
    if tooLarge:
        tess._error(_e.GLU_TESS_COORD_TOO_LARGE)
    if tess.mesh is None:
        if len(tess.cache) < _TESS_MAX_CACHE:
            tess.cache.append((clamped, data))
            return
        tess._empty_cache()
    tess._add_vertex(clamped, data)


def gluTessEndPolygon(tess):
    tess._require_state(_T_IN_POLYGON)
    tess.state = _T_DORMANT
    try:
        if tess.mesh is None:
            if not tess.flagBoundary and _render_cache(tess):
                return  # the easy cases (one convex contour) go quickly
            tess._empty_cache()
        _project_polygon(tess)
        _compute_interior(tess)
        mesh = tess.mesh
        if not tess.fatalError:
            if tess.boundaryOnly:
                _set_winding_number(mesh, 1, True)
            else:
                _tessellate_interior(mesh)
            if tess._has_render_callbacks():
                if tess.boundaryOnly:
                    _render_boundary(tess, mesh)
                else:
                    _render_mesh(tess, mesh)
    finally:
        tess.polygonData = _NULL
        tess.mesh = None


# Obsolete calls, for backward compatibility


def gluBeginPolygon(tess):
    gluTessBeginPolygon(tess, _NULL)
    gluTessBeginContour(tess)


def gluNextContour(tess, type_):
    gluTessEndContour(tess)
    gluTessBeginContour(tess)


def gluEndPolygon(tess):
    gluTessEndContour(tess)
    gluTessEndPolygon(tess)
