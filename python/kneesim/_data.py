"""Where the knee's data (the Lenhart 2015 meshes of the 3D view) is for this package: the
native side reads `$KNEESIM_DATA_DIR` at run time (never a path fixed at build time)."""
import os
import pathlib

VAR = "KNEESIM_DATA_DIR"


def package_data():
    """The package's `data/` when it holds `lenhart2015/` (the wheel ships the meshes there;
    in the repository `python/kneesim/data/lenhart2015` links to `data/lenhart2015`), or None."""
    d = pathlib.Path(__file__).resolve().parent / "data"
    return d if (d / "lenhart2015").is_dir() else None


def use_package_data():
    """Sets `$KNEESIM_DATA_DIR` to the package's data unless it is set already."""
    d = package_data()
    if d is not None and VAR not in os.environ:
        os.environ[VAR] = str(d)
