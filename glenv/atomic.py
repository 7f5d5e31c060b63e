"""Atomic file output: a file, or a set of files, is either written whole or not touched."""
import contextlib
import os
import tempfile


def _default_mode():
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


@contextlib.contextmanager
def _temporary(path):
    """A temporary file beside `path`, removed at exit unless it was moved into place."""
    folder = os.path.dirname(os.path.abspath(path))
    name, ext = os.path.splitext(os.path.basename(path))
    # the extension stays last: some writers pick the format from the name
    fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=f".tmp{ext}", dir=folder)
    os.close(fd)
    try:
        yield tmp
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def _commit(pairs):
    """Move each temporary file onto its path; if one move fails, put every earlier path back
    as it was (the old file, or no file) before the error propagates."""
    mode = _default_mode()
    done = []  # (path, backup of the old file or None), for paths already replaced
    backups = []
    try:
        for tmp, path in pairs:
            os.chmod(tmp, mode)  # mkstemp makes it 0600
            backup = None
            if len(pairs) > 1 and os.path.exists(path):
                backup = tmp + ".old"
                os.link(path, backup)
                backups.append(backup)
            os.replace(tmp, path)
            done.append((path, backup))
    except BaseException:
        for path, backup in reversed(done):
            if backup is None:
                os.remove(path)
            else:
                os.rename(backup, path)
        raise
    finally:
        for backup in backups:
            if os.path.exists(backup):
                os.remove(backup)


@contextlib.contextmanager
def atomic_outputs(paths):
    """Yields temporary paths, one beside each of `paths`; when the block succeeds they replace
    `paths` all together, with the permissions a plain open() would give. On any error no
    path changes and no temporary file is left."""
    paths = [os.fspath(p) for p in paths]
    with contextlib.ExitStack() as stack:
        tmps = [stack.enter_context(_temporary(p)) for p in paths]
        yield tmps
        _commit(list(zip(tmps, paths)))


@contextlib.contextmanager
def atomic_output(path):
    """atomic_outputs for one file: yields its temporary path."""
    with atomic_outputs([path]) as (tmp,):
        yield tmp
