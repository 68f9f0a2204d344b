"""The model file as a dict: load it, edit it, pass it back as `model=`."""
import json
import os

from . import _native


class Model(dict):
    """A model file as nested dicts and lists (the TOML's tables, keys in its units).

    `source` names the file in messages; `base_dir` is where its relative paths (impact
    CSV, cartilage meshes) start. Both survive edits and `copy.deepcopy`.
    """

    def __init__(self, data, source="<model dict>", base_dir=None):
        super().__init__(data)
        self.source = source
        self.base_dir = base_dir


def load(path=None, set=None):
    """The model file at `path` (default: the built-in models/shin2007.toml), validated, with
    the `set={key: value}` overrides applied, as a `Model` dict."""
    text, source, base_dir = _native.model_json(spec(path, set))
    return Model(json.loads(text), source=source, base_dir=base_dir)


def default_toml():
    """The text of the built-in model file."""
    return _native.default_model_toml()


def spec(model, set=None):
    """What the native side loads: `(model_json, path, base_dir, source, overrides)`."""
    overrides = sets(set)
    if model is None:
        return (None, None, None, None, overrides)
    if isinstance(model, (str, os.PathLike)):
        return (None, os.fspath(model), None, None, overrides)
    if isinstance(model, dict):
        return (
            json.dumps(model),
            None,
            getattr(model, "base_dir", None),
            getattr(model, "source", "<model dict>"),
            overrides,
        )
    raise TypeError(
        f"model must be None, a path or a model dict, not {type(model).__name__}"
    )


def sets(overrides):
    """`{key: value}` as the native `[(key, float)]`, in the dict's order."""
    if overrides is None:
        return []
    if not isinstance(overrides, dict):
        raise TypeError(f"set must be a dict of key: value, not {type(overrides).__name__}")
    return [(str(k), float(v)) for k, v in overrides.items()]
