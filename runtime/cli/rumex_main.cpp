// The rumex command.
#include <iostream>

#include "rumex_cli.hpp"

int main(int argc, char** argv) { return rumex::cli::run_rumex(argc, argv, std::cout, std::cerr); }
