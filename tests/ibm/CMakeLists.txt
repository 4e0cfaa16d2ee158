# tests for palabos-ibm/ibm
