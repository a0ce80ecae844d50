// fail: prints, then returns 3: the run must end with exit code 3 (tohost = 7).
#include <stdio.h>

int main() {
  printf("fail: this image exits with code 3\n");
  return 3;
}
