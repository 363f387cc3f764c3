// libgmsh 4.8.4 leaks on some of its paths: LeakSanitizer reads these
// suppressions in the asan build; in other builds this function is unused.
extern "C" const char* __lsan_default_suppressions() { return "leak:libgmsh.so\n"; }
