"""Speed measurements of fuzzy-diag (``fuzzy-diag bench``); not part of the test suite."""
