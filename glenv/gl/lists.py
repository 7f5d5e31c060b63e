"""Display lists: glGenLists, glNewList/glEndList, glCallList(s) (Mesa's dlist.c)."""

from .. import enums as E
from .._lazy import lazy_numpy
from ..context import current
from ..errors import GLError
from ..lists import DrawOp, ListCompiler
from ..state import MAX_LIST_NESTING
from . import _entry as _machinery
from ._entry import _Silenced, _entry, _entry_zero, _enum, _fail, _outside_begin, _recorded, as_8_bit
from .arrays import _TYPES

np = lazy_numpy(__name__)


@_entry_zero
def glGenLists(count):
    ctx = current()
    _outside_begin(ctx, "glGenLists")
    if int(count) < 0:
        _fail(E.GL_INVALID_VALUE, "glGenLists", "negative range")
    if int(count) == 0:
        return 0
    first = ctx.next_list
    ctx.next_list += int(count)
    for name in range(first, first + int(count)):
        ctx.lists.setdefault(name, None)  # reserved, still empty
    return first


@_entry
def glNewList(name, mode):
    ctx = current()
    _outside_begin(ctx, "glNewList")
    if ctx.compiler is not None:  # checked first: Mesa's save_NewList fails whatever the arguments
        _fail(E.GL_INVALID_OPERATION, "glNewList", "glNewList inside glNewList")
    if int(name) == 0:
        _fail(E.GL_INVALID_VALUE, "glNewList", "list name 0")
    mode = _enum(mode, (E.GL_COMPILE, E.GL_COMPILE_AND_EXECUTE), "glNewList", "mode")
    ctx.compiler = ListCompiler(int(name), mode, ctx.state)


@_entry
def glEndList():
    ctx = current()
    _outside_begin(ctx, "glEndList")
    compiler = ctx.compiler
    if compiler is None:
        _fail(E.GL_INVALID_OPERATION, "glEndList", "glEndList without glNewList")
    ctx.compiler = None
    if ctx.immediate is not None:
        ctx.immediate = None  # a glBegin compiled (GL_COMPILE) without its glEnd: the list ends it
    compiler.finish(ctx.state)
    old = ctx.lists.get(compiler.name)
    if old is not None:
        old.release()
    ctx.lists[compiler.name] = compiler.list
    ctx.next_list = max(ctx.next_list, compiler.name + 1)


def _execute_list(ctx, name, depth):
    display_list = ctx.lists.get(name)
    if display_list is None:
        return
    if depth > MAX_LIST_NESTING:
        return  # GL stops nesting silently at the limit
    state = ctx.state
    for op in display_list.ops:
        if isinstance(op, DrawOp):
            ctx.renderer.draw(state, op.batch_for(state))
        elif op[0] is _call_list_apply:
            _execute_list(ctx, op[1][0], depth + 1)
        else:
            try:
                op[0](ctx, *op[1])
            except (_Silenced, GLError):
                if _machinery.error_checking:
                    raise


def _call_list_apply(ctx, name):
    _execute_list(ctx, name, 1)


def _call_list(ctx, name, function):
    _outside_begin(ctx, function)
    if ctx.compiler is not None:
        ctx.compiler.list.add((_call_list_apply, (name,)))
        if not ctx.compiler.executes:
            return
    if name == 0 and function == "glCallList":
        # Mesa's _mesa_CallList; glCallLists and nested calls skip list 0 silently
        _fail(E.GL_INVALID_VALUE, "glCallList", "list name 0")
    _execute_list(ctx, name, 1)


@_entry
def glCallList(name):
    _call_list(current(), int(name), "glCallList")


@_entry
def glCallLists(*args):
    """glCallLists(lists) as PyOpenGL's, or glCallLists(n, type, lists)."""
    ctx = current()
    if len(args) == 3:
        count, type_, lists = args
        dtype = _TYPES.get(int(type_))
        if dtype is None:
            _fail(E.GL_INVALID_ENUM, "glCallLists", f"{int(type_):#x} is not a list-name type")
        if isinstance(lists, (bytes, str)):
            lists = list(as_8_bit(lists))
        names = np.asarray(lists).astype(dtype).ravel()[:int(count)]
    else:
        lists = args[0]
        if isinstance(lists, (bytes, str)):
            lists = list(as_8_bit(lists))
        names = np.asarray(lists).ravel()
    for name in names:
        _call_list(ctx, ctx.list_base + int(name), "glCallLists")


@_recorded
def glListBase(ctx, base):
    ctx.list_base = int(base)


@_entry
def glDeleteLists(first, count):
    ctx = current()
    _outside_begin(ctx, "glDeleteLists")
    if int(count) < 0:
        _fail(E.GL_INVALID_VALUE, "glDeleteLists", "negative range")
    for name in range(int(first), int(first) + int(count)):
        display_list = ctx.lists.pop(name, None)
        if display_list is not None:
            display_list.release()


@_entry_zero
def glIsList(name):
    ctx = current()
    _outside_begin(ctx, "glIsList")
    # names from glGenLists are lists already (empty ones), as in Mesa
    return E.GL_TRUE if int(name) in ctx.lists else E.GL_FALSE
