varplan_add_plugin(newton SOURCES newton_solver.cpp)
