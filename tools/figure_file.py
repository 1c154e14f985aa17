"""Writing a figure the way pera writes every file of a run folder (docs/run_outputs.md).

The PNG goes to a temporary file made next to its target under a fresh name (.pera-tmp.<name>.
<random>, created exclusively and never through a symlink: tempfile.mkstemp opens it with
O_CREAT | O_EXCL | O_NOFOLLOW), is synced, and is renamed onto the target (a rename replaces a
symlink at the target, never what it points to). A fixed temporary name would be followed if a
symlink were planted there. Shared by plot_run.py, plot_sweep.py and plot_tune.py, with the one
reader of a value from a YAML file pera wrote (first_match).
"""

import os
import re
import tempfile


def save_png(fig, path, dpi=100):
    folder, name = os.path.split(path)
    fd, tmp = tempfile.mkstemp(prefix=".pera-tmp.%s." % name, dir=folder or ".")
    try:
        with os.fdopen(fd, "wb") as f:
            # Metadata pinned so that the same data give the same bytes.
            fig.savefig(f, dpi=dpi, format="png", metadata={"Software": None})
            f.flush()
            os.fsync(f.fileno())
        # mkstemp makes it 0600; a figure is as readable as the run's other files (0666 less
        # the umask, as pera's own files are).
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def first_match(path, pattern, convert, default):
    """convert(group 1) of the first line of the file that matches the regular expression, or
    `default` when the file is missing, no line matches or the value does not convert. The files
    read are pera's own (summary.yaml, scenario.yaml: one value a line, lists in flow style), so
    a line pattern is enough and the scripts need no YAML module beside matplotlib."""
    try:
        with open(path) as f:
            for line in f:
                m = re.match(pattern, line)
                if m:
                    return convert(m.group(1))
    except (OSError, ValueError):
        pass
    return default
