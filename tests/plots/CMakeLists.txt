# Python checks of the post-processing scripts (matplotlib, Agg backend) on synthetic input, and their
# refusal of bad input: the accuracy-cost report (benchmarks/accuracy_cost_report.py) and the plots a run
# ends with (scripts/plots/).
foreach(check AccuracyCostReport:test_accuracy_cost_report TrailingEdge:test_plot_trailing_edge
              RunFigures:test_plot_run_figures)
  string(REPLACE ":" ";" check ${check})
  list(GET check 0 name)
  list(GET check 1 file)
  add_test(NAME plots${name} COMMAND ${PIBM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${file}.py)
  set_tests_properties(plots${name} PROPERTIES TIMEOUT 300 LABELS "plots;python;np1")
endforeach()
