# tests for palabos-ibm/solid
