"""The one exception type for user mistakes.

The CLI turns a `SlinkyInputError` into a one-line message and exit code 2, with no traceback.
Anything else escaping the library is a bug and keeps its traceback.
"""


class SlinkyInputError(ValueError):
    """Bad user input: the message says what is wrong and how to fix it."""
