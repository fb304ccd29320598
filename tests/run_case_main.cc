// The TEST_TARGET of the parameter-file tests: deal.II's harness runs
// "TEST_TARGET NAME.prm", and this hands the case to a runner script
// (run_case.sh for sulcus, run_morph_case.sh for sulcus-morph) together with
// the executable and the folder of the real brain surfaces (all fixed at
// configure time).
#include <unistd.h>

#include <cstdio>

int
main(int argc, char **argv)
{
  if (argc != 2)
  {
    std::fprintf(stderr, "usage: %s NAME.prm\n", argv[0]);
    return 2;
  }
  execl("/bin/sh",
        "sh",
        SULCUS_RUN_CASE,
        SULCUS_EXECUTABLE,
        argv[1],
        SULCUS_DATA_DIR,
        static_cast<char *>(nullptr));
  std::perror("run_case: cannot start /bin/sh");
  return 1;
}
