# tests of footnav::sim
