// illegal: executes an illegal instruction (the all-zero word) with no trap handler
// installed (mtvec keeps its reset value). A run must stop there with a clear message; it
// must not reach the second printf (exit code 1 if it does).
#include <stdio.h>

int main() {
  printf("illegal: executing an illegal instruction (.word 0) with no trap handler\n");
  __asm__ volatile(".word 0" ::: "memory");
  printf("illegal: ERROR: the illegal instruction did not stop the run\n");
  return 1;
}
