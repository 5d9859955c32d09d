#include <iostream>
int main() { std::cout << "spudsim\n"; return 0; }
