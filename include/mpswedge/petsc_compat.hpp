// PETSc 3.18 (Debian 12) predates PETSC_SUCCESS; newer PETSc defines it.
#pragma once

#include <petscsys.h>

#if PETSC_VERSION_LT(3, 19, 0) && !defined(PETSC_SUCCESS)
#define PETSC_SUCCESS 0
#endif
