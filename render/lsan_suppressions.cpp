// Mesa's OSMesa keeps a few small allocations per context until exit (its framebuffer list);
// LeakSanitizer reads this hook from the executable (the render tests and the granbox binary
// link this file) so the sanitizer suite can check our code.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\nleak:libLLVM\nleak:libgallium\n";
}
