int main() { return 0; }  // written next
