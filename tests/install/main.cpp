// Consumer of an installed cosk: builds a capsule and prints its face count.
#include <cosk/cosk.h>

#include <iostream>

int main() {
  const cosk::Mesh capsule = cosk::make_capsule();
  std::cout << "capsule faces: " << capsule.F.rows() << '\n';
  return capsule.F.rows() > 0 && cosk::component_count(capsule) == 1 ? 0 : 1;
}
