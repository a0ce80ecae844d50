# The firmware images, one line each. Read by firmware/CMakeLists.txt (which builds them)
# and by firmware/ExternalFirmware.cmake (which tells the host build where they are and what
# a run of each must give), each defining arborist_firmware_image() its own way.
#
#   arborist_firmware_image(NAME [RUNTIME uart|semihost] [TRAP] [OPT flags...]
#                           EXIT code|trap [OUTPUT "text the console shows"])
#
#   RUNTIME  uart (default): printf on the UART, exit through tohost;
#            semihost: picolibc's semihost library (printf via SYS_WRITEC, exit via SYS_EXIT)
#   TRAP     links the HAL's trap entry (arborist::hal::trap::install)
#   OPT      optimisation flags instead of ARBORIST_FW_OPT
#   EXIT     the exit code a correct run ends with, or "trap": the run must stop on an
#            unhandled trap
#   OUTPUT   a line the console must show
arborist_firmware_image(hello EXIT 0 OUTPUT "hello from arborist firmware")
arborist_firmware_image(fail EXIT 3 OUTPUT "fail: this image exits with code 3")
arborist_firmware_image(timer_irq TRAP EXIT 0 OUTPUT "timer_irq: interrupt 3:")
arborist_firmware_image(semihost_hello RUNTIME semihost EXIT 0 OUTPUT "hello from arborist firmware (semihosting)")
arborist_firmware_image(illegal EXIT trap OUTPUT "illegal: executing an illegal instruction")
arborist_firmware_image(ecall_user TRAP EXIT 0 OUTPUT "ecall_user: ecall from U-mode")
arborist_firmware_image(loop_bench EXIT 0 OUTPUT "loop_bench:")
arborist_firmware_image(gdb_target OPT -Og EXIT 0 OUTPUT "gdb_target: g_counter = 55")
arborist_firmware_image(accel_probe EXIT 0 OUTPUT "accel_probe: ID=0x41524254")
arborist_firmware_image(plan TRAP EXIT 2 OUTPUT "plan: no plan parameter block")
arborist_firmware_image(accel_errors EXIT 0 OUTPUT "accel_errors: 55 of 55 cases as specified")
arborist_firmware_image(minstret_write EXIT 0 OUTPUT "minstret_write: after all ones and one instruction minstret = 0, minstreth = 0")
arborist_firmware_image(longrun EXIT 0 OUTPUT "longrun: 200 queries, ")
