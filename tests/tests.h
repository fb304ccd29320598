#ifndef sulcus_tests_tests_h
#define sulcus_tests_tests_h

// The small part of deal.II's own tests/tests.h that our tests need (that
// header is not installed by Debian's package): deallog goes to the file
// "output" that the harness compares, with a fixed number of digits.

#include <deal.II/base/logstream.h>

#include <fstream>
#include <iomanip>

std::ofstream deallogfile;

inline void
initlog(const unsigned int precision = 6)
{
  deallogfile.open("output");
  deallogfile << std::setprecision(precision);
  dealii::deallog.attach(deallogfile);
  dealii::deallog.depth_console(0);
}

#endif
