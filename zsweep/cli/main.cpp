#include <cstdio>
int main() { std::puts("zsweep"); return 0; }
