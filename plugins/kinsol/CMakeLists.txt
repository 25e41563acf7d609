find_package(SUNDIALS 6 REQUIRED COMPONENTS kinsol nvecserial sunmatrixband sunlinsolband sunmatrixdense sunlinsoldense sunlinsolspgmr)
varplan_add_plugin(kinsol SOURCES kinsol_solver.cpp joint_block_preconditioner.cpp LIBRARIES
  SUNDIALS::kinsol SUNDIALS::nvecserial SUNDIALS::sunmatrixband SUNDIALS::sunlinsolband
  SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense SUNDIALS::sunlinsolspgmr)
