// A shared library with no Qt plugin metadata, as a user might drop into a
// plugin folder by mistake.

extern "C" int kinemaTestPlainLibrary()
{
    return 42;
}
