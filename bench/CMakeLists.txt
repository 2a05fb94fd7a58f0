# The bench binary (issue 4) is built here.
