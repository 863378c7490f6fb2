/* nop.c - a C program that does nothing: what a process costs to start
 * here (make bench compares a whole kinestat run with it). */
int main(void)
{
	return 0;
}
