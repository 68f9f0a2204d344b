"""Where the knee's data (the Lenhart 2015 meshes of the 3D view) is for this package: the
native side reads `$KNEESIM_DATA_DIR` at run time (never a path fixed at build time)."""
import os
import pathlib

VAR = "KNEESIM_DATA_DIR"


def package_data():
    """The package's own `data/` (an installed wheel that ships it), else the repository's
    `data/` two levels up (the editable install: python/kneesim/ in the repository); the
    first that holds `lenhart2015/`, or None."""
    here = pathlib.Path(__file__).resolve().parent
    for d in (here / "data", here.parents[1] / "data"):
        if (d / "lenhart2015").is_dir():
            return d
    return None


def use_package_data():
    """Sets `$KNEESIM_DATA_DIR` to the package's data unless it is set already."""
    d = package_data()
    if d is not None and VAR not in os.environ:
        os.environ[VAR] = str(d)
