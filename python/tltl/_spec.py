"""tltl.compile and tltl.interpret, and the Spec they return: the checked spec's layout,
atoms and constants, and one callable per formula."""

import collections
import os

import numpy as np

from . import _cache, _compile, _config, _tltl
from ._errors import SpecError

Field = collections.namedtuple("Field", "name offset size lo hi is_vector boolean",
                               defaults=(False,))
Field.__doc__ = ("A state field: its offset and size in a state row, its bounds (or None), and "
                 "whether it is Boolean (`: bool`, values 0 and 1).")
Atom = collections.namedtuple("Atom", "text scale scale_kind")
Atom.__doc__ = "A comparison: its source text, its scale and how the scale was chosen."
Diagnostic = collections.namedtuple("Diagnostic", "file line column severity message")
Diagnostic.__doc__ = "One diagnostic of the front end (1-based line and column)."


def _read_source(path_or_text):
    """(text as bytes, file name in messages, whether it came from a file)."""
    if isinstance(path_or_text, os.PathLike):
        path = os.fspath(path_or_text)
    elif isinstance(path_or_text, str):
        looks_like_path = "\n" not in path_or_text and (
            path_or_text.endswith(".tltl") or os.path.isfile(path_or_text))
        if not looks_like_path:
            return path_or_text.encode("utf-8"), "<string>", False
        path = path_or_text
    else:
        raise TypeError(f"expected a spec path or text, got {type(path_or_text).__name__}")
    try:
        with open(path, "rb") as f:
            return f.read(), path, True
    except FileNotFoundError:
        raise FileNotFoundError(2, f"spec file not found: {path}", path) from None
    except IsADirectoryError:
        raise IsADirectoryError(21, f"spec path is a directory: {path}", path) from None


def check(path_or_text, *, name=None):
    """Runs the front end; returns the checked spec or raises SpecError (every error)."""
    text, file_name, from_file = _read_source(path_or_text)
    default_name = name or ("" if from_file else "spec")
    checked = _tltl.check_spec(text, file_name, default_name)
    if not checked.ok:
        raise SpecError(checked.rendered, [Diagnostic(*d) for d in checked.diagnostics])
    return checked


class Spec:
    """A checked spec and its formulas. Each formula is an attribute (``spec.phi``) unless its
    name is one of the attributes below, and always an item (``spec["phi"]``)."""

    _reserved = frozenset({"name", "source", "file", "state_dim", "fields", "atoms", "constants",
                           "formulas", "layout", "rho_max", "compiled", "library", "cache_hit",
                           "slice", "warnings"})

    def __init__(self, checked, formulas, library=None, cache_hit=False):
        self.name = checked.name
        self.source = checked.text
        self.file = checked.file_name
        self.state_dim = checked.state_dim
        self.layout = checked.layout
        self.rho_max = checked.rho_max
        self.fields = tuple(Field(n, off, size, lo, hi, vec, boolean)
                            for n, off, size, vec, lo, hi, boolean in checked.fields)
        self.atoms = tuple(Atom(*a) for a in checked.atoms)
        self.constants = {}
        for cname, is_vector, values in checked.constants:
            if is_vector:
                arr = np.array(values, dtype=np.float64)
                arr.flags.writeable = False
                self.constants[cname] = arr
            else:
                self.constants[cname] = float(values[0])
        self.warnings = tuple(Diagnostic(*d) for d in checked.diagnostics)
        self.formulas = tuple(f.name for f in formulas)
        self.compiled = library is not None
        self.library = library  # the kernel library's path, or None when interpreted
        self.cache_hit = cache_hit
        self._by_name = {f.name: f for f in formulas}
        for f in formulas:
            if f.name not in self._reserved:
                setattr(self, f.name, f)

    def __getitem__(self, formula):
        try:
            return self._by_name[formula]
        except KeyError:
            raise KeyError(f"spec {self.name} has no formula {formula!r} "
                           f"(its formulas: {', '.join(self.formulas)})") from None

    def slice(self, field):
        """The columns of state field ``field`` in a state row, as a slice."""
        for f in self.fields:
            if f.name == field:
                return slice(f.offset, f.offset + f.size)
        raise KeyError(f"spec {self.name} has no state field {field!r}")

    def __repr__(self):
        kind = "compiled" if self.compiled else "interpreted"
        return f"<tltl.Spec {self.layout}, formulas {', '.join(self.formulas)} ({kind})>"


def _load(checked, path):
    lib = _tltl.Library(path)
    if lib.abi() != _tltl.WRAPPER_ABI or lib.state_dim() != checked.state_dim:
        raise RuntimeError(f"{path} does not match the spec")
    return [_tltl.Formula(checked, i, lib) for i in range(len(checked.formulas))]


def _load_entry(checked, library):
    """The cached library ``library`` loaded as a Spec (a hit), or None when there is none or
    it is damaged (then it is built again)."""
    if not os.path.exists(library):
        return None
    try:
        return Spec(checked, _load(checked, library), library, cache_hit=True)
    except RuntimeError:
        return None


def compile(path_or_text, *, name=None, cache_dir=None):
    """Checks a spec (a path, or the spec's text), builds its kernel library with the C++
    compiler (or takes it from the cache) and loads it. ``name`` names the spec when it has
    no ``spec`` declaration (default: the file's stem, or ``spec`` for text). Raises SpecError,
    CompilerNotFoundError, CompilerError, FileNotFoundError."""
    checked = check(path_or_text, name=name)
    cxx, flags = _compile.compiler_command()
    header_name = f"{checked.name}.hpp"
    header = checked.header()
    wrapper = checked.wrapper(header_name)
    key = _cache.library_key(header, wrapper, _config.VERSION, " ".join(cxx), flags,
                             _tltl.WRAPPER_ABI)
    directory = os.path.join(os.fspath(cache_dir or _cache.default_cache_dir()), key)
    os.makedirs(directory, exist_ok=True)
    library = os.path.join(directory, f"{checked.name}.so")
    hit = _load_entry(checked, library)  # without the lock: a hit need not wait
    if hit is not None:
        return hit
    with _cache.entry_lock(directory):
        hit = _load_entry(checked, library)  # built while this one waited for the lock
        if hit is not None:
            return hit
        _cache.write_atomic(os.path.join(directory, header_name), header)
        source = os.path.join(directory, f"{checked.name}_wrapper.cc")
        _cache.write_atomic(source, wrapper)
        _compile.build_library(source, library, cxx, flags)
    return Spec(checked, _load(checked, library), library, cache_hit=False)


def interpret(path_or_text, *, name=None):
    """Checks a spec and returns it with formulas evaluated by the reference interpreter: no
    compiler needed, exact values (``spec.phi(states)``, batch too), no gradient or smooth
    kernels, and much slower than ``compile``."""
    checked = check(path_or_text, name=name)
    return Spec(checked, [_tltl.Formula(checked, i) for i in range(len(checked.formulas))])
