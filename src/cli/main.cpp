#include <iostream>
int main() { std::cout << "tvplan " << TVPLAN_VERSION << "\n"; return 0; }
