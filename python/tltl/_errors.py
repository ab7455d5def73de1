"""The exceptions of the tltl module."""


class SpecError(ValueError):
    """The spec has errors. ``str(e)`` is the rendered diagnostics (``file:line:col: error:
    message``, the source line and a caret, for every error), as ``tltlc check`` prints them;
    ``e.diagnostics`` lists them as :class:`Diagnostic` tuples."""

    def __init__(self, rendered, diagnostics):
        super().__init__(rendered.rstrip("\n"))
        self.rendered = rendered
        self.diagnostics = diagnostics


class CompilerError(RuntimeError):
    """The C++ compiler failed on a spec's kernel library. ``e.stderr`` holds its output and
    ``e.command`` the command line."""

    def __init__(self, message, command=None, stderr=""):
        super().__init__(message)
        self.command = command
        self.stderr = stderr


class CompilerNotFoundError(CompilerError):
    """No C++ compiler to build a spec's kernels; ``tltl.interpret(...)`` needs none."""
