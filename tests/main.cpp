// Catch2 main under PETSc: PetscInitialize before the tests, PetscFinalize after.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <petscsys.h>

int main(int argc, char **argv) {
  // Catch2 reads the command line; PETSc gets none of it.
  int pargc = 1;
  char **pargv = argv;
  if (PetscInitialize(&pargc, &pargv, NULL, NULL)) return 1;
  int result = Catch::Session().run(argc, argv);
  if (PetscFinalize()) return 1;
  return result;
}
