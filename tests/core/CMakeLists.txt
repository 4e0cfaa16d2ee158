# tests for palabos-ibm/core
pibm_add_test(coreTests SOURCES stagePipelineTest.cpp NP 1 2)
