# tests for palabos-ibm/rigid
