#include "rtri.h"
#include "rtri_test.h"
int main(void) { CHECK(1, "placeholder"); return rtri_test_summary("core"); }
