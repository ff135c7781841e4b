"""The ``fuzzy-diag`` command line: it only wires the packages together and draws."""
