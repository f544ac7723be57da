"""The ``kr`` command: parses arguments, calls the libraries, prints. No logic of its own."""
