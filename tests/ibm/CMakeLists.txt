# tests for palabos-ibm/ibm
pibm_add_test(ibmKernelTests SOURCES kernelTest.cpp LABELS unit)
pibm_add_test(ibmTransferTests SOURCES transferTest.cpp NP 1 2 LABELS unit mpi)
pibm_add_test(ibmForcingTests SOURCES forcingTest.cpp NP 1 2 LABELS physics mpi)
