// hello: printf over the UART, exit code 0.
#include <stdio.h>

int main() {
  printf("hello from arborist firmware\n");
  return 0;
}
