# tests of footnav::eval
