"""wrplot.py -- what the plot scripts share: writing a PNG atomically.

The figure goes to a temporary file in the target's directory, gets the
permissions a new file would have under the umask, and is renamed over the
target: an interrupted or failed plot leaves no partial PNG (STYLE.md).
"""

import os
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def save_png(fig, path, dpi):
    fd, tmp = tempfile.mkstemp(suffix=".png", dir=os.path.dirname(os.path.abspath(path)))
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=dpi)
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise
    finally:
        plt.close(fig)
