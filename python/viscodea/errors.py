"""The binding's exceptions: one class per kind of failure the library
reports, chosen by its status code (vsc_status, viscodea.h), never by the
text. The message is the library's own, unchanged.

    ViscodeaError                   every failure; .status .key .message .file .line
      ConfigError (ValueError)      a bad configuration: VSC_EINVAL, VSC_ERANGE
        UnknownKeyError             VSC_EUNKNOWN_KEY
        UnknownSectionError         VSC_EUNKNOWN_SECTION
        MissingKeyError             VSC_EMISSING
      InputFormatError (ValueError) malformed INI or CSV text: VSC_EFORMAT
      InputFileError (OSError)      an input file cannot be read: VSC_EIO
      NumericalError (ArithmeticError)  the computation failed
        SolverError                 VSC_ESOLVER
        NoEquilibriumError          VSC_ENOEQUIL
        NoConvergenceError          VSC_ENOCONV
      StoppedError                  a progress callback stopped it: VSC_ESTOPPED
      OutOfMemoryError (MemoryError)    VSC_ENOMEM
"""


class ViscodeaError(Exception):
    """A failure reported by the library (or a bad argument to the binding).

    status  the library's vsc_status code (negative), see viscodea.STATUS
    key     "section.key" concerned, or ""
    message the library's text (with file and line for input files)
    file    the input file whose content is at fault, or ""
    line    its 1-based line, or 0
    """

    def __init__(self, message, status=-1, key="", file="", line=0):
        Exception.__init__(self, message)
        self.message = message
        self.status = status
        self.key = key
        self.file = file
        self.line = line

    def __str__(self):
        return self.message


class ConfigError(ViscodeaError, ValueError):
    """A configuration the library refuses: a bad value, a value out of its range."""


class UnknownKeyError(ConfigError):
    """A key the section does not have (the message suggests the nearest)."""


class UnknownSectionError(ConfigError):
    """A section the configuration does not have."""


class MissingKeyError(ConfigError):
    """A key the configuration needs is not given."""


class InputFormatError(ViscodeaError, ValueError):
    """Malformed INI or CSV text; .file and .line name the place."""


class InputFileError(ViscodeaError, OSError):
    """An input file cannot be read."""

    def __init__(self, message, status=-10, key="", file="", line=0):
        ViscodeaError.__init__(self, message, status, key, file, line)

    def __str__(self):
        return self.message


class NumericalError(ViscodeaError, ArithmeticError):
    """The computation failed (never a result)."""


class SolverError(NumericalError):
    """The time integrator failed."""


class NoEquilibriumError(NumericalError):
    """No mechanical equilibrium."""


class NoConvergenceError(NumericalError):
    """An iteration did not converge."""


class StoppedError(ViscodeaError):
    """A progress callback stopped the computation."""


class OutOfMemoryError(ViscodeaError, MemoryError):
    """The library ran out of memory."""


# status name (VSC_STATUS_TABLE) -> class
_BY_STATUS = {
    "VSC_EINVAL": ConfigError,
    "VSC_ERANGE": ConfigError,
    "VSC_EUNKNOWN_KEY": UnknownKeyError,
    "VSC_EUNKNOWN_SECTION": UnknownSectionError,
    "VSC_EMISSING": MissingKeyError,
    "VSC_EFORMAT": InputFormatError,
    "VSC_EIO": InputFileError,
    "VSC_ESOLVER": SolverError,
    "VSC_ENOEQUIL": NoEquilibriumError,
    "VSC_ENOCONV": NoConvergenceError,
    "VSC_ESTOPPED": StoppedError,
    "VSC_ENOMEM": OutOfMemoryError,
}


def for_status(name):
    """The class for a status name ("VSC_EIO"); ViscodeaError for one this
    binding does not know."""
    return _BY_STATUS.get(name, ViscodeaError)
