# tests of footnav::io
