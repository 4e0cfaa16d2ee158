# tests for palabos-ibm/units
pibm_add_test(unitsTests SOURCES unitConverterTest.cpp)
