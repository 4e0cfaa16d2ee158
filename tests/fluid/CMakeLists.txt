# tests for palabos-ibm/fluid
pibm_add_test(fluidTests SOURCES poiseuilleTest.cpp taylorGreenTest.cpp qCriterionTest.cpp absorbingLayerTest.cpp imposedVelocityTest.cpp NP 1 2 LABELS physics)
