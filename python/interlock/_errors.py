"""interlock.InputError, raised for every problem with input (files, contacts
built in Python, options). Kept apart from the extension so that the
extension's exception translator and the pure-Python checks raise the same
class."""


class InputError(ValueError):
    """Bad input: ``file`` (may be empty), ``place`` (a JSON pointer such as
    ``/contacts/3/normal/1``, ``line 12``, ``byte 162``, an option name, or
    empty) and ``problem`` (what is wrong). ``str(error)`` is the one line
    the CLI prints: ``FILE: PLACE: PROBLEM``. ``point``: where the problem
    is (an overlap, a face crossing itself), exactly, as a tuple of
    Fractions; None when it is not at a point."""

    def __init__(self, message: str, file: str = "", place: str = "", problem: str = "", point=None):
        super().__init__(message)
        self.file = file
        self.place = place
        self.problem = problem or message
        self.point = point

    @classmethod
    def at(cls, file: str, place: str, problem: str) -> "InputError":
        message = ": ".join(part for part in (file, place, problem) if part)
        return cls(message, file, place, problem)

    def __reduce__(self):
        return (type(self), (str(self), self.file, self.place, self.problem, self.point))
