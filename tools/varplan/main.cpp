#include <iostream>

#include "varplan/commands.h"

int main(int argc, char** argv) {
  return varplan::cli::run(argc, argv, std::cout, std::cerr);
}
