# Tests are added below.
