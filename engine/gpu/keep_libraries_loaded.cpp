// Built into AddressSanitizer builds only (S2D_SANITIZE=address): dlclose does nothing, so the
// Vulkan driver and layers the loader opens stay mapped until the process ends. LeakSanitizer
// reports its leaks at exit; a library unloaded by then leaves its allocations as
// "<unknown module>" frames that no suppression can name, and the reports of s2d's own code
// would drown among them. Defined in the executable, this dlclose comes before libc's for
// every library the process loads.
extern "C" int dlclose(void*) { return 0; }
