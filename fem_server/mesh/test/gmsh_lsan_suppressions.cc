// libgmsh 4.8.4 leaks on some of its paths (its MSH 2.2 reader when it
// rejects a file, STL classification): LeakSanitizer reads these
// suppressions in the asan build; in other builds this function is unused.
extern "C" const char* __lsan_default_suppressions() { return "leak:libgmsh.so\n"; }
