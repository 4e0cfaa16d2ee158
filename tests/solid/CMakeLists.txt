# tests for palabos-ibm/solid (equation (7) of the paper, no fluid)
pibm_add_test(solidTests
  SOURCES lagrangianGridTest.cpp elasticModelTest.cpp cantileverTest.cpp swingingFilamentTest.cpp
          timeSchemeTest.cpp inextensibilityTest.cpp explicitSchemeTest.cpp newtonTest.cpp
  LABELS solid)
