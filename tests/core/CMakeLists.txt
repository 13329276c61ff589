# tests of footnav::core
