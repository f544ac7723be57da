"""The assembly knowledge base, built on :mod:`frames` and :mod:`rules`."""
