// The rumex-gen command: the generator's command line over this project's models.
#include "catalog.hpp"

int main(int argc, char** argv) { return rumex::gen::run_generator_cli(argc, argv, rumex::models::catalog()); }
