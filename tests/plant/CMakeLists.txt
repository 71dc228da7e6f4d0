# tests of plant
