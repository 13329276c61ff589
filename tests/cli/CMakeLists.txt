# tests of the command line
