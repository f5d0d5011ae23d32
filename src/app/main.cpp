#include "app/cli.h"

int main(int argc, char** argv) { return shutter::run_cli(argc, argv); }
