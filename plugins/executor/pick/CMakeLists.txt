fewgrasp_add_plugin(pick SOURCES pick_executor.cpp pick_plugin.cpp)
